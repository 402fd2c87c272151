// The CPU mirror of the many-light path (render/passes/many_lights.h, issue 18): the frame's many-light members
// (render/lgh/many_lights.h) as isotropic level-0 lights, their own hierarchy (build_lgh_cpu), the splat with
// the isotropic profile, and with direct.shadows the same k-sample selection, Embree shadow rays and ratio
// denoise as the VPLs' shadowed LGH light.
#pragma once
#include <vector>

#include "render/cpu/cpu_renderer.h"
#include "runtime/image.h"
#include "shared/lgh.h"

namespace render::cpu {

class RayScene;

struct ManyLightsCpu {
    shared::LghHeader header{};
    std::vector<shared::GridLight> lights;   // the hierarchy the splat drew
    rt::Image unshadowed;                    // "many.unshadowed"
    rt::Image s, u;                          // "many.shadow.s", "many.shadow.u" (direct.shadows on)
    rt::Image direct;                        // "many.direct"
    uint32_t members = 0;
};

// The many-light term of the frame (empty images when it has no members). With `header` and `lights` (the GPU's
// "many.lgh"), the splat sums those grid lights instead of building its own.
rt::Result<ManyLightsCpu> cpu_many_lights(const FrameSnapshot& snap, const GBufferImages& g, const RayScene& rays,
                                          const shared::LghHeader* header = nullptr,
                                          const std::vector<shared::GridLight>* lights = nullptr);

}  // namespace render::cpu
