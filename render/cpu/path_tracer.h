// The unbiased reference: a progressive CPU path tracer on Embree (gi=pathtrace). Diffuse surfaces, every light
// type by next-event estimation with shadow rays, cosine-sampled bounces, Russian roulette after the third
// bounce, no G-term clamp — so its difference from the VPL sum is the VPLs' bias (clamping, bounce cap).
// Light comes from the analytic lights only; material emission is seen by the camera, as on the other paths.
// Camera rays go through pixel centres, like the G-buffer's, so the images line up pixel for pixel.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include "render/snapshot/frame_snapshot.h"
#include "runtime/error.h"
#include "runtime/image.h"

namespace render::cpu {

class RayScene;

struct PathTraceOptions {
    uint32_t spp = 64;
    uint32_t max_depth = 64;
    uint32_t seed = 0;
    bool progress = false;        // a progress bar on stderr
};

PathTraceOptions path_trace_options(const FrameSnapshot& snap);

rt::Image path_trace(const FrameSnapshot& snap, const RayScene& rays, const PathTraceOptions& options);

// A key for the converged reference of `snap` under `options`: a hash of the camera, geometry, materials,
// lights, size and options (scene edits change it).
uint64_t reference_key(const FrameSnapshot& snap, const PathTraceOptions& options);

// The path-traced image, read from `cache_dir` when a reference with the same key is there, else rendered and
// written there (nothing depends on the cache existing). Empty cache_dir: no cache.
rt::Result<rt::Image> path_trace_cached(const FrameSnapshot& snap, const RayScene& rays,
                                        const PathTraceOptions& options, const std::string& cache_dir);

// $GRIDLIGHT_CACHE_DIR, else $XDG_CACHE_HOME/gridlight, else ~/.cache/gridlight.
std::string default_cache_dir();

}  // namespace render::cpu
