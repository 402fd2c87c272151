// The `arena` built-in scene: a small game level for motion, temporal and long-run tests.
#pragma once
#include <cstdint>

#include "runtime/scene/scene.h"

namespace rt {

struct ArenaOptions {
    uint32_t point_lights = 300;  // small coloured point lights moving on scripted paths (100 .. 100,000 in the
                                  // many-light benchmark); their total power is that of 300 of them at any count
    uint32_t seed = 1;            // placement and colours of the lights
    float light_range = 3.0f;     // range of the small lights, metres; 0 = unbounded (many-light members, issue 18)
    uint32_t sun_vpl_paths = 0;   // > 0: the sun is a VPL emitter launching this many paths (2 bounces)
};

Scene make_arena(const ArenaOptions& options);

// The options from the settings `arena.lights`, `arena.light_range`, `arena.sun_vpls` (runtime/settings.cpp);
// defaults where they are not set.
ArenaOptions arena_options(const Settings& settings);

}  // namespace rt
