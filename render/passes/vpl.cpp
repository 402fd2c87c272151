#include "render/passes/vpl.h"

#include "render/vk/cmd.h"
#include "render/vk/context.h"

namespace render::passes {

namespace {

vk::BufferDesc vpls_desc(uint32_t capacity) {
    return {VkDeviceSize(std::max<uint32_t>(capacity, 1)) * sizeof(shared::Vpl), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
            vk::MemoryUsage::gpu, "vpls"};
}
const vk::BufferDesc k_count_desc{16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu, "vpls.count"};
vk::BufferDesc emitters_desc(size_t emitters) {
    return {std::max<VkDeviceSize>(emitters, 1) * sizeof(shared::GpuEmitter), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
            vk::MemoryUsage::gpu, "vpl.emitters"};
}

// The memory `held` keeps when it is at least `desc.size` bytes, else what a new buffer of `desc` takes.
rt::Result<uint64_t> kept_or_new(vk::Context& ctx, const vk::Buffer& held, const vk::BufferDesc& desc) {
    if (held && held.size() >= desc.size) return uint64_t(held.memory_bytes());
    GL_TRY_ASSIGN(const VkDeviceSize bytes, vk::buffer_memory_bytes(ctx, desc));
    return uint64_t(bytes);
}

}  // namespace

uint64_t VplStorage::memory_bytes() const {
    return vpls_.memory_bytes() + count_.memory_bytes() + emitters_.memory_bytes();
}

rt::Result<uint64_t> VplStorage::memory_bytes_after(vk::Context& ctx, uint32_t capacity, size_t emitters) const {
    GL_TRY_ASSIGN(const uint64_t v, kept_or_new(ctx, vpls_, vpls_desc(capacity)));
    GL_TRY_ASSIGN(const uint64_t c, kept_or_new(ctx, count_, k_count_desc));
    GL_TRY_ASSIGN(const uint64_t e, kept_or_new(ctx, emitters_, emitters_desc(emitters)));
    return v + c + e;
}

rt::Status VplStorage::reserve(vk::Context& ctx, uint32_t capacity) {
    const uint32_t want = std::max<uint32_t>(capacity, 1);
    if (vpls_ && capacity_ >= want) return {};
    GL_TRY_ASSIGN(vpls_, vk::Buffer::create(ctx, vpls_desc(want)));
    if (!count_) {
        GL_TRY_ASSIGN(count_, vk::Buffer::create(ctx, k_count_desc));
    }
    capacity_ = want;
    vpl_state = {};
    count_state = {};
    host_count_known = false;
    return {};
}

rt::Status VplStorage::set_emitters(vk::Context& ctx, const std::vector<shared::GpuEmitter>& emitters) {
    const vk::BufferDesc desc = emitters_desc(emitters.size());
    if (!emitters_ || emitters_.size() < desc.size) {
        GL_TRY_ASSIGN(emitters_, vk::Buffer::create(ctx, desc));
    }
    return vk::upload(ctx, emitters_, emitters.data(), emitters.size() * sizeof(shared::GpuEmitter));
}

rt::Status VplStorage::set_empty(vk::Context& ctx, const VplInputs& in) {
    const uint32_t zero[4] = {0, 0, 0, 0};
    GL_TRY(vk::upload(ctx, count_, zero, sizeof(zero)));
    inputs = in;
    host_count = 0;
    host_overflow = 0;
    host_count_known = true;
    return {};
}

VplInputs vpl_inputs_of(const FrameSnapshot& snap) {
    VplInputs in;
    in.geometry_version = snap.geometry_version;
    in.emitter_version = snap.emitter_version;
    in.vpl_count = snap.settings.integer("vpl.count");
    in.seed = snap.settings.integer("seed");
    return in;
}

rt::Result<VplHandles> add_vpls(graph::FrameGraph& g, PassEnv& env, const VplPlan& plan, VplStorage& storage,
                                bool regenerate, BufferHandle& counters) {
    VplHandles out;
    out.capacity = storage.capacity();
    out.generated = regenerate;
    graph::ImportedBuffer iv;
    iv.buffer = storage.vpls().handle();
    iv.size = storage.vpls().size();
    iv.state = storage.vpl_state;
    graph::ImportedBuffer ic;
    ic.buffer = storage.count().handle();
    ic.size = storage.count().size();
    ic.state = storage.count_state;
    out.vpls = g.import_buffer("vpls", iv);
    out.count = g.import_buffer("vpls.count", ic);
    if (!regenerate) return out;

    GL_TRY_ASSIGN(const vk::Pipeline* gen, env.pipelines.compute("vpl/generate.comp"));
    GL_TRY_ASSIGN(const vk::Pipeline* reduce, env.pipelines.compute("util/scan_reduce.comp"));
    GL_TRY_ASSIGN(const vk::Pipeline* blocks, env.pipelines.compute("util/scan_blocks.comp"));
    GL_TRY_ASSIGN(const vk::Pipeline* compact, env.pipelines.compute("vpl/compact.comp"));
    GL_TRY(storage.set_emitters(env.ctx, plan.emitters));
    graph::ImportedBuffer ie;
    ie.buffer = storage.emitters().handle();
    ie.size = storage.emitters().size();
    const BufferHandle emitters = g.import_buffer("vpl.emitters", ie);

    const uint32_t slots = std::max<uint32_t>(plan.slots, 1);
    const uint32_t block_count = (slots + 255) / 256;
    struct GenData {
        BufferHandle slots, flags, counters, emitters;
        SceneHandles h;
    };
    const SceneHandles sh = env.h;
    struct GenPush {
        glm::vec3 center;
        float radius;
        uint32_t emitter_count, total_paths, seed;
        float ray_epsilon;
    } gen_push{env.snap.scene_bounds.center(), env.snap.scene_radius, uint32_t(plan.emitters.size()), plan.paths,
               plan.seed, env.snap.ray_epsilon};
    const GenData& gd = g.add_pass<GenData>(
        "vpl-generate",
        [&](graph::Builder& b, GenData& d) {
            d.slots = b.write(b.create_buffer("vpl.slots", {VkDeviceSize(slots) * sizeof(shared::Vpl)}),
                              Access::storage_write_compute);
            d.flags = b.write(b.create_buffer("vpl.flags", {VkDeviceSize(slots) * 4}), Access::storage_write_compute);
            d.counters = b.write(counters, Access::storage_read_write_compute);
            d.emitters = b.read(emitters, Access::storage_read_compute);
            d.h.lights = b.read(sh.lights, Access::storage_read_compute);
            d.h.positions = b.read(sh.positions, Access::storage_read_compute);
            d.h.normals = b.read(sh.normals, Access::storage_read_compute);
            d.h.uvs = b.read(sh.uvs, Access::storage_read_compute);
            d.h.triangles = b.read(sh.triangles, Access::storage_read_compute);
            d.h.meshes = b.read(sh.meshes, Access::storage_read_compute);
            d.h.instances = b.read(sh.instances, Access::storage_read_compute);
            d.h.materials = b.read(sh.materials, Access::storage_read_compute);
            d.h.textures = b.read(sh.textures, Access::storage_read_compute);
            d.h.texels = b.read(sh.texels, Access::storage_read_compute);
            d.h.bvh = b.read(sh.bvh, Access::storage_read_compute);
        },
        [gen, gen_push](graph::PassContext& pc, const GenData& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*gen);
            cmd.bindings(vk::Bindings()
                             .buffer(1, pc.buffer(d.h.lights))
                             .buffer(2, pc.buffer(d.emitters))
                             .buffer(3, pc.buffer(d.h.positions))
                             .buffer(4, pc.buffer(d.h.normals))
                             .buffer(5, pc.buffer(d.h.uvs))
                             .buffer(6, pc.buffer(d.h.triangles))
                             .buffer(7, pc.buffer(d.h.meshes))
                             .buffer(8, pc.buffer(d.h.instances))
                             .buffer(9, pc.buffer(d.h.materials))
                             .buffer(10, pc.buffer(d.h.textures))
                             .buffer(11, pc.buffer(d.h.texels))
                             .buffer(12, pc.buffer(d.h.bvh))
                             .buffer(13, pc.buffer(d.slots))
                             .buffer(14, pc.buffer(d.flags))
                             .buffer(15, pc.buffer(d.counters)));
            cmd.push(gen_push);
            cmd.dispatch_linear(gen_push.total_paths);
        });
    counters = gd.counters;

    struct CompactData {
        BufferHandle slots, flags, blocks, totals, vpls, count;
    };
    const uint32_t capacity = plan.capacity;
    const CompactData& cd = g.add_pass<CompactData>(
        "vpl-compact",
        [&](graph::Builder& b, CompactData& d) {
            d.slots = b.read(gd.slots, Access::storage_read_compute);
            d.flags = b.read(gd.flags, Access::storage_read_compute);
            d.blocks = b.write(b.create_buffer("vpl.blocks", {VkDeviceSize(block_count) * 4}),
                               Access::storage_read_write_compute);
            d.totals = b.write(b.create_buffer("vpl.totals", {16}), Access::storage_read_write_compute);
            d.vpls = b.write(out.vpls, Access::storage_write_compute);
            d.count = b.write(out.count, Access::storage_write_compute);
        },
        [reduce, blocks, compact, slots, block_count, capacity](graph::PassContext& pc, const CompactData& d) {
            vk::Cmd& cmd = pc.cmd();
            auto compute_to_compute = [&] {
                cmd.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                   VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                   VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            };
            cmd.bind(*reduce);
            cmd.bindings(vk::Bindings().buffer(0, pc.buffer(d.flags)).buffer(1, pc.buffer(d.blocks)));
            cmd.push(slots);
            cmd.dispatch_linear(slots);
            compute_to_compute();
            cmd.bind(*blocks);
            cmd.bindings(vk::Bindings().buffer(0, pc.buffer(d.blocks)).buffer(1, pc.buffer(d.totals)));
            cmd.push(block_count);
            cmd.dispatch(1);
            compute_to_compute();
            cmd.bind(*compact);
            cmd.bindings(vk::Bindings()
                             .buffer(0, pc.buffer(d.flags))
                             .buffer(1, pc.buffer(d.blocks))
                             .buffer(2, pc.buffer(d.slots))
                             .buffer(3, pc.buffer(d.vpls))
                             .buffer(4, pc.buffer(d.totals))
                             .buffer(5, pc.buffer(d.count)));
            struct { uint32_t slots, capacity; } push{slots, capacity};
            cmd.push(push);
            cmd.dispatch_linear(slots);
        });
    out.vpls = cd.vpls;
    out.count = cd.count;
    return out;
}

}  // namespace render::passes
