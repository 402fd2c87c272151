// Builds an LGH outside a renderer's frame (tests, benchmarks, tools): one frame graph that imports the VPL
// buffers, adds the build passes and executes them; when the vertex capacity did not fit (overflow, or mostly
// unused) the storage is refitted to what the build needed and the build runs again. Also the reference for
// wiring add_lgh_build into a renderer.
#pragma once
#include <vector>

#include "render/graph/vulkan_backend.h"
#include "render/lgh/build.h"
#include "render/vk/buffer.h"
#include "shared/vpl.h"

namespace render::lgh {

struct LghRun {
    shared::LghHeader header{};
    std::vector<graph::PassTiming> timings;   // the build's passes, in execution order
    int attempts = 1;                          // 2 when the storage was refitted and the build ran again
};

class LghRunner {
public:
    LghRunner(vk::Context& ctx, passes::PipelineCache& pipelines) : ctx_(ctx), pipelines_(pipelines), backend_(ctx) {}

    // Builds the LGH of vpls[0..min(count word, capacity)) into `storage` (reserved for `capacity` first if
    // smaller) on `grid`. `count` holds the count word at offset 0.
    rt::Result<LghRun> build(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity, LghStorage& storage,
                             const LghParams& params, const LghGrid& grid = {});

private:
    rt::Result<LghRun> build_once(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                  LghStorage& storage, const LghParams& params, const LghGrid& grid);
    vk::Context& ctx_;
    passes::PipelineCache& pipelines_;
    graph::VulkanBackend backend_;
};

// The build input of a VPL buffer and its count word (at offset 0) imported into `g` as "vpls", "vpls.count".
LghInput import_vpl_input(graph::FrameGraph& g, const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity);

// Uploads VPLs and their count word to two new GPU buffers.
struct VplBuffers {
    vk::Buffer vpls, count;
    uint32_t capacity = 0;
};
rt::Result<VplBuffers> upload_vpls(vk::Context& ctx, const std::vector<shared::Vpl>& vpls, uint32_t count,
                                   uint32_t capacity);

}  // namespace render::lgh
