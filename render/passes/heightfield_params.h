// The constants of one terrain's height-field GI (shared::HfParams, shaders/shared/heightfield.h) from the
// snapshot, and the sizes of its pyramids and receiver grids: one definition for the GPU passes and the CPU
// mirror.
#pragma once
#include <cstddef>

#include "render/snapshot/frame_snapshot.h"
#include "shared/heightfield.h"

namespace render::passes {

shared::HfParams heightfield_params(const FrameSnapshot& snap, const TerrainSnapshot& terrain);

// Entries of all pyramid levels together.
size_t heightfield_pyramid_entries(const shared::HfParams& p);
inline size_t heightfield_receivers(const shared::HfParams& p) { return size_t(p.rec_w) * p.rec_d; }

// GPU bytes one terrain's height-field GI holds (what render/passes/heightfield.cpp allocates): constants,
// height staging, height pyramid (fp32), radiance pyramid (RGBA fp32), sky product SH (9 RGB fp32 per receiver),
// indirect SH (9 RGB fp32 per receiver; two more such buffers for `bounces` >= 2; one more for the key swath).
size_t heightfield_memory_bytes(const shared::HfParams& p, uint32_t bounces);

// Analytic lights the bounce pass handles per dispatch (loop bound: lights x area samples x march samples
// stays below 60,000 iterations per invocation, under llvmpipe's 65,535).
uint32_t heightfield_lights_per_dispatch(const shared::HfParams& p);

}  // namespace render::passes
