#include "render/lgh/runner.h"

#include <algorithm>

#include "render/passes/pass_env.h"
#include "render/vk/context.h"

namespace render::lgh {

rt::Result<LghRun> LghRunner::build_once(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                         LghStorage& storage, const LghParams& params, const LghGrid& grid) {
    graph::FrameGraph g(1, 1);
    LghInput in = import_vpl_input(g, vpls, count, capacity);
    in.grid = grid;
    GL_TRY_ASSIGN(LghHandles h, add_lgh_build(g, LghEnv{ctx_, pipelines_}, in, storage, params));
    (void)h;
    GL_TRY(g.compile());
    GL_TRY_ASSIGN(graph::ExecuteResult ex, backend_.execute(g));
    storage.end_frame(g, true);
    LghRun run;
    run.timings = std::move(ex.timings);
    GL_TRY_ASSIGN(run.header, storage.read_header(ctx_));
    return run;
}

rt::Result<LghRun> LghRunner::build(const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity,
                                    LghStorage& storage, const LghParams& params, const LghGrid& grid) {
    if (!storage.header() || storage.capacity().vpls < capacity || storage.capacity().accumulation != params.accumulation)
        GL_TRY(storage.reserve(ctx_, estimate_capacity(capacity, params.accumulation)));
    GL_TRY_ASSIGN(LghRun run, build_once(vpls, count, capacity, storage, params, grid));
    GL_TRY_ASSIGN(const bool refit, storage.fit(ctx_, run.header));
    if (!refit) return run;
    GL_TRY_ASSIGN(LghRun again, build_once(vpls, count, capacity, storage, params, grid));
    again.attempts = 2;
    if (again.header.overflow)
        return rt::Error{rt::str("lgh build: still over capacity after refitting the storage to ",
                                 storage.capacity().vertices, " vertices (needed ", again.header.required_vertices, ")")};
    return again;
}

LghInput import_vpl_input(graph::FrameGraph& g, const vk::Buffer& vpls, const vk::Buffer& count, uint32_t capacity) {
    LghInput in;
    in.vpls = passes::import_buffer(g, "vpls", vpls);
    in.count = passes::import_buffer(g, "vpls.count", count);
    in.capacity = capacity;
    return in;
}

rt::Result<VplBuffers> upload_vpls(vk::Context& ctx, const std::vector<shared::Vpl>& vpls, uint32_t count,
                                   uint32_t capacity) {
    VplBuffers b;
    b.capacity = std::max<uint32_t>(capacity, 1);
    GL_TRY_ASSIGN(b.vpls, vk::Buffer::create(ctx, {uint64_t(b.capacity) * sizeof(shared::Vpl),
                                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu, "vpls"}));
    if (!vpls.empty())
        GL_TRY(vk::upload(ctx, b.vpls, vpls.data(), std::min<size_t>(vpls.size(), b.capacity) * sizeof(shared::Vpl)));
    GL_TRY_ASSIGN(b.count, vk::create_buffer_with_data(ctx, {0, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                             "vpls.count"},
                                                       &count, sizeof(count)));
    return b;
}

}  // namespace render::lgh
