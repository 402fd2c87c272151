// Bounds every scene loader enforces on the values it accepts (glTF files, JSON scene files), beyond
// finiteness: a float32 renderer (Embree, the GPU) breaks on positions, scales and clip planes far outside
// them — rays with an origin of 1e38 or a near plane of 1e-10 trip Embree's ray-validity assertion, and a
// scale of 1e30 turns vertices into infinities. Values outside are rejected naming the field, not clamped.
#pragma once
#include <cstdint>

namespace rt {

// Largest |coordinate| of a position (entity, light, camera, vertex), metres. float32 spacing there is 1 m;
// squared distances (up to ~1e27 with the largest scale) stay finite.
inline constexpr double k_max_coordinate = 1.0e7;
// Per-axis |scale| of a transform.
inline constexpr double k_min_scale = 1.0e-6, k_max_scale = 1.0e6;
// Camera clip planes: the near plane at least this far (metres), far / near at most this ratio. Camera rays are
// unprojected through the float32 inverse view-projection, whose far-plane w loses all precision near
// far / near = 1e7-1e8 (measured: 1e7 renders, 1e8 gives invalid rays); 1e6 keeps a 10x margin.
inline constexpr double k_min_camera_near = 1.0e-6;
inline constexpr double k_max_camera_far_over_near = 1.0e6;
// Most bounces of a VPL emitter's paths: the renderer's loop bound (render::k_max_vpl_bounces; a test in
// tests/catalogue checks that the two agree).
inline constexpr std::uint32_t k_max_vpl_bounces = 8;

}  // namespace rt
