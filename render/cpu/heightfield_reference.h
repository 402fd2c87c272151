// Embree references for the height-field GI (issue H1, notes A.10), on the triangulated terrain (and whatever
// else the scene holds) through the CPU mirror's RayScene:
// - the exact horizon along an azimuth by ray casting (binary search on elevation: along one azimuth of a
//   height field the occluded elevations form one interval [-1, horizon]);
// - the visibility SH by quadrature of that exact visibility (the ray-cast horizon at many azimuths, the
//   elevation integral in closed quadrature per azimuth);
// - a path-traced image of what "terrain.gi" approximates: the environment seen through the real geometry
//   plus `bounces` bounces of interreflected light (sky + analytic lights with exact shadows + emission at each
//   bounce vertex), same environment function (not its SH), same albedos, on the terrain's pixels.
#pragma once
#include <cstdint>

#include "render/cpu/cpu_renderer.h"
#include "render/cpu/ray_scene.h"
#include "render/snapshot/frame_snapshot.h"
#include "runtime/image.h"
#include "shared/heightfield_sh.h"

namespace render::cpu {

// World position of terrain sample (i, j) (fractional allowed: heights bilinear), lifted `lift` metres along
// the terrain's up.
glm::vec3 terrain_point(const TerrainSnapshot& t, glm::vec2 sample, float lift);

// Sine of the exact horizon seen from terrain sample position `sample` (texel units) along grid azimuth φ
// (radians, direction (cos φ, sin φ) in (i, j)), by `iterations` bisection steps of occlusion rays.
float reference_horizon_sin(const RayScene& rays, const TerrainSnapshot& t, glm::vec2 sample, float phi,
                            int iterations = 24);

// Visibility SH (terrain SH axes) at `sample` from the exact horizon at `azimuths` azimuths (midpoint rule) and
// 24-point Gauss–Legendre in the polar angle above it.
shared::HfSh reference_visibility_sh(const RayScene& rays, const TerrainSnapshot& t, glm::vec2 sample,
                                     int azimuths = 512);

struct TerrainReferenceOptions {
    int spp = 64;           // paths per pixel (cosine-weighted at every vertex)
    int bounces = 1;        // interreflection bounces (0 = sky only)
    uint32_t seed = 1;
};

struct TerrainReference {
    rt::Image gi, sky, indirect;   // as the stage outputs of the same names; zero off the terrains
};

// The path-traced reference on the terrain pixels of `g` (every terrain of the snapshot).
TerrainReference reference_terrain_gi(const FrameSnapshot& snap, const GBufferImages& g, const RayScene& rays,
                                      const TerrainReferenceOptions& options);

}  // namespace render::cpu
