// Many direct lights through the LGH (issue 18): which point lights of a frame are many-light members, and the
// isotropic "VPL" buffer made from them that their own hierarchy is built over.
//
// Membership is a setting, not a component flag (the 32-byte ecs::PointLight stays as it is and the decision
// is a function of the FrameSnapshot alone, as both the GPU graph and the CPU mirror need it):
//   direct.many_lights = on    every eligible point light is a member
//                        off   none (every light gets one shadow ray per pixel in the `direct` pass)
//                        auto  on when more than direct.many_lights.threshold (default 64) lights are eligible
// Eligible: point lights of unbounded range (range 0). Directional, spot and area lights (sun, hero spot) and
// range-limited point lights are key lights: exact shadows from the direct pass. The LGH aggregates lights into
// grid lights and cannot apply a per-light range window, so a range-limited light keeps the exact path rather
// than silently losing its window.
//
// A member enters the hierarchy as a level-0 light at its position with flux Φ = 4π I (shared/vpl.h:
// isotropic_flux), normal 0, and is splatted with the isotropic profile (shared/lgh_splat.h).
#pragma once
#include <cstdint>
#include <vector>

#include "render/snapshot/frame_snapshot.h"
#include "shared/vpl.h"

namespace render::lgh {

struct ManyLights {
    std::vector<uint32_t> members;   // indices into FrameSnapshot::lights, ascending
    std::vector<uint8_t> member;     // per light of the snapshot: 1 = member (the direct pass leaves it out)
    bool empty() const { return members.empty(); }
    bool is_member(uint32_t light) const { return light < member.size() && member[light] != 0; }
};

bool many_light_eligible(const shared::GpuLight& light);
ManyLights many_light_members(const FrameSnapshot& snap);

// The members as isotropic level-0 lights, in member order: position, flux 4π I, normal 0, slot = light index.
std::vector<shared::Vpl> many_light_vpls(const FrameSnapshot& snap, const ManyLights& members);

}  // namespace render::lgh
