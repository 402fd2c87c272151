// Synthetic VPLs for tests and benchmarks until (and beside) real VPL generation: deterministic functions of
// (count, seed) through the shared counter-based hash.
#pragma once
#include <cstdint>
#include <vector>

#include "shared/vpl.h"

namespace render::lgh {

// A surface-like distribution in a room of edge `size` (corner at the origin): the six walls, two boxes and a
// sphere, VPLs uniform by area with the surface normal facing into the room, flux of varied colour with a
// heavy tail (bright first bounces, dim later ones); a fraction of the VPLs sits in a few tight spots as a
// spot light's bounces would.
std::vector<shared::Vpl> synthetic_room_vpls(uint32_t count, uint32_t seed, float size = 10.0f);

// Uniform in a box, random normals (a volume: the worst case for sparse storage).
std::vector<shared::Vpl> synthetic_volume_vpls(uint32_t count, uint32_t seed, glm::vec3 lo, glm::vec3 hi);

}  // namespace render::lgh
