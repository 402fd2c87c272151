// Many direct lights through the LGH (issue 18), the GPU passes. The frame's many-light members
// (render/lgh/many_lights.h) are uploaded as an isotropic "VPL" buffer when they change, their own hierarchy is
// built over it with the same build as the VPLs' (passes "many-lgh-*", storage "many.lgh.*"), and it is splatted
// with the isotropic emission profile; visibility comes from the same k-sample selection, shadow rays and
// ratio estimator (direct.shadows), denoised:
//   many-lgh-*           the hierarchy (only when the members moved or the build settings changed; else imported)
//   many-lgh-splat-args, many-lgh-splat-tiles, many-lgh-splat-quads, many-shadow-clear, many-lgh-splat
//                                                            unshadowed light + shadow-sample selection
//   many-shadow-trace, many-shadow-denoise                   S, U and splat x R
// Stage outputs: "many.unshadowed", "many.shadow.s", "many.shadow.u", "many.direct" (the term compose adds).
// No interleaving and no temporal filter on this path (the lgh.* blending settings, shadow.samples,
// shadow.min_level and shadow.jitter are shared with the VPLs' hierarchy). None of these passes exist in a frame
// without members.
#pragma once
#include <optional>
#include <vector>

#include "render/frame_outputs.h"
#include "render/lgh/build.h"
#include "render/lgh/many_lights.h"
#include "render/passes/gbuffer.h"
#include "render/passes/lgh_shadow.h"
#include "render/passes/lgh_splat.h"
#include "render/passes/pass_env.h"
#include "render/vk/buffer.h"

namespace render::passes {

// The persistent state of the many-light path: the members' buffer (and its count word) and their hierarchy.
struct ManyLightStorage {
    ManyLightStorage() { lgh.set_name_prefix("many."); }
    vk::Buffer vpls, count;             // shared::Vpl[capacity], {uint count; uint 0}
    uint32_t capacity = 0;
    std::vector<shared::Vpl> uploaded;  // what the buffer holds
    bool valid = false;
    graph::ResourceState vpl_state, count_state;
    lgh::LghStorage lgh;
    lgh::LghParams lgh_params;          // of the hierarchy in `lgh`
};

// Device memory the storage holds; and what it will hold after a frame with `members` members whose hierarchy
// accumulates as `acc` (asked of the driver, nothing allocated): for the memory budget.
uint64_t many_light_memory_bytes(const ManyLightStorage& s);
rt::Result<uint64_t> many_light_memory_after(vk::Context& ctx, const ManyLightStorage& s, uint32_t members,
                                             lgh::Accumulation acc);

struct ManyLightFrame {
    VplHandles vpls;                    // the members' buffer as graph resources ("many.vpls", "many.vpls.count")
    lgh::LghHandles lgh;
    lgh::LghParams params;
    SplatOutputs splat;
    std::optional<ShadowImages> shadow;
    ImageHandle direct;                 // "many.direct"
    uint32_t members = 0;
};

// The splat options of the many-light path: splat_options(snap) with the isotropic profile, the "many" names,
// no interleaving, shadow samples when direct.shadows.
SplatOptions many_light_splat_options(const FrameSnapshot& snap);

// Uploads the members when they changed and adds the passes. Call end_many_lights() after the frame executed.
// `count_overdraw`: the splat also counts its fragments per pixel ("many.lgh.overdraw"; --stats gives the
// counters many.lgh.overdraw.* and many.lgh.rasterised.*).
rt::Result<ManyLightFrame> add_many_lights(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                           ManyLightStorage& storage, const lgh::ManyLights& members,
                                           BufferHandle& counters, bool count_overdraw = false);

// After the frame: keeps the buffers' states and, after a build, refits the hierarchy's storage; returns true
// when the build overflowed the storage (it has been refitted: render the frame again).
// With `want_lgh` (a request for "many.lgh"), the hierarchy goes to out.buffers["many.lgh.lights"] and
// ["many.lgh.header"] (read before a refit); counters "many.members", "many.levels", "many.grid_lights".
rt::Result<bool> end_many_lights(vk::Context& ctx, const graph::FrameGraph& g, ManyLightStorage& storage,
                                 const ManyLightFrame& f, bool want_lgh, FrameOutputs& out);

}  // namespace render::passes
