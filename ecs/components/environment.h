// Environment: distant light arriving from every direction (the sky). One per scene (extract takes the first
// and warns about others); its Transform, if any, is ignored. Radiance in W/(m²·sr), linear RGB.
//
// Kinds (the direction ω is a world direction; θ its angle from world +Y):
//   uniform    L(ω) = sky for ω·Y >= 0, ground below.
//   overcast   the CIE standard overcast sky (Moon & Spencer 1942): L(ω) = sky·(1 + 2cos θ)/3 for ω·Y >= 0,
//              i.e. `sky` is the zenith radiance and the horizon is a third as bright; ground below.
//   equirect   a latitude-longitude map (runtime texture handle, linear RGBA): row v = θ/π from the top
//              (+Y) down, column u = 0.5 + atan2(ω.x, -ω.z)/(2π) - rotation/(2π) (u = 0.5 looks along -Z),
//              times `sky`; `ground` is unused.
// The height-field GI path lights terrain with it through its SH projection (render/snapshot/extract_terrain);
// the CPU references evaluate it exactly.
#pragma once
#include <cstdint>

#include <glm/vec3.hpp>

#include "ecs/components/conventions.h"

namespace ecs {

struct Environment {
    enum class Kind : std::uint8_t { uniform, overcast, equirect };
    Kind kind = Kind::overcast;
    glm::vec3 sky{1.0f};                  // uniform: sky radiance; overcast: zenith radiance; equirect: scale
    glm::vec3 ground{0.0f};               // radiance below the horizontal plane (uniform, overcast)
    std::uint32_t texture = no_handle;    // equirect: runtime texture handle
    float rotation = 0.0f;                // equirect: turn of the map about +Y, radians
};

}  // namespace ecs
