#include "render/passes/vpl.h"

#include <utility>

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

rt::Status VplStorage::reserve_slots(vk::Context& ctx, uint32_t slots) {
    const VkDeviceSize bytes = VkDeviceSize(std::max<uint32_t>(slots, 1)) * sizeof(shared::Vpl);
    if (slots_ && slots_.size() == bytes) return {};
    GL_TRY_ASSIGN(slots_, vk::Buffer::create(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                                                   "vpl.slots"}));
    GL_TRY_ASSIGN(flags_, vk::Buffer::create(ctx, {VkDeviceSize(std::max<uint32_t>(slots, 1)) * 4,
                                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu, "vpl.flags"}));
    slots_state = flags_state = {};
    emitter_keys.clear();   // nothing traced into them yet
    return {};
}

void VplStorage::release_slots() {
    slots_ = {};
    flags_ = {};
    slots_state = flags_state = {};
    emitter_keys.clear();
}

std::vector<std::string> emitter_keys_of(const VplPlan& plan, const FrameSnapshot& snap) {
    std::vector<std::string> keys;
    for (const shared::GpuEmitter& e : plan.emitters) {
        std::string k(reinterpret_cast<const char*>(&e), sizeof(e));
        if (e.light < snap.lights.size())
            k.append(reinterpret_cast<const char*>(&snap.lights[e.light]), sizeof(shared::GpuLight));
        keys.push_back(std::move(k));
    }
    return keys;
}

std::optional<std::vector<uint32_t>> changed_emitters(const std::vector<std::string>& now, const VplStorage& storage) {
    if (!storage.has_slots() || storage.emitter_keys.size() != now.size()) return std::nullopt;
    std::vector<uint32_t> changed;
    for (size_t i = 0; i < now.size(); ++i) {
        const std::string& was = storage.emitter_keys[i];
        // The slot layout (first_path, path_count, max_bounces, first_slot: bytes 4..20) must be the same.
        if (was.size() != now[i].size() || was.compare(4, 16, now[i], 4, 16) != 0) return std::nullopt;
        if (was != now[i]) changed.push_back(uint32_t(i));
    }
    return changed;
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
                                bool regenerate, BufferHandle& counters, const std::vector<uint32_t>* only) {
    VplHandles out;
    out.capacity = storage.capacity();
    out.generated = regenerate;
    out.vpls = import_buffer(g, "vpls", storage.vpls(), storage.vpl_state);
    out.count = import_buffer(g, "vpls.count", storage.count(), storage.count_state);
    if (!regenerate) return out;

    GL_TRY_ASSIGN(const vk::Pipeline* gen, env.pipelines.compute("vpl/generate.comp"));
    GL_TRY_ASSIGN(const vk::Pipeline* reduce, env.pipelines.compute("util/scan_reduce.comp"));
    GL_TRY_ASSIGN(const vk::Pipeline* blocks, env.pipelines.compute("util/scan_blocks.comp"));
    GL_TRY_ASSIGN(const vk::Pipeline* compact, env.pipelines.compute("vpl/compact.comp"));
    GL_TRY(storage.set_emitters(env.ctx, plan.emitters));
    const BufferHandle emitters = import_buffer(g, "vpl.emitters", storage.emitters());

    const uint32_t slots = std::max<uint32_t>(plan.slots, 1);
    const uint32_t block_count = (slots + 255) / 256;
    if (only && !storage.has_slots()) return rt::Error{"vpl: a partial regeneration needs the persistent slots"};
    if (storage.has_slots() && storage.slots().size() < VkDeviceSize(slots) * sizeof(shared::Vpl))
        return rt::Error{rt::str("vpl: the persistent slots hold fewer than ", slots, " VPLs (VplStorage::reserve_slots)")};
    // Slot ranges of the emitters traced again (bytes), in order.
    std::vector<VkBufferCopy> ranges;
    VkDeviceSize changed_bytes = 0;
    if (only) {
        for (uint32_t e : *only) {
            const shared::GpuEmitter& em = plan.emitters.at(e);
            const VkDeviceSize n = VkDeviceSize(em.path_count) * em.max_bounces * sizeof(shared::Vpl);
            if (n == 0) continue;
            ranges.push_back({VkDeviceSize(em.first_slot) * sizeof(shared::Vpl), changed_bytes, n});
            changed_bytes += n;
        }
    }
    BufferHandle slots_in, flags_in;
    if (storage.has_slots()) {
        slots_in = import_buffer(g, "vpl.slots", storage.slots(), storage.slots_state);
        flags_in = import_buffer(g, "vpl.flags", storage.flags(), storage.flags_state);
    }
    if (only) {
        out.partial = true;
        out.changed_slots = uint32_t(changed_bytes / sizeof(shared::Vpl));
        struct SaveData {
            BufferHandle slots, removed;
        };
        const SaveData& sd = g.add_pass<SaveData>(
            "vpl-save",
            [&](graph::Builder& b, SaveData& d) {
                d.slots = b.read(slots_in, Access::transfer_src);
                d.removed = b.write(b.create_buffer("vpl.removed", {std::max<VkDeviceSize>(changed_bytes, 4)}),
                                    Access::transfer_dst);
            },
            [ranges](graph::PassContext& pc, const SaveData& d) {
                if (!ranges.empty())
                    vkCmdCopyBuffer(pc.cmd().handle(), pc.buffer(d.slots), pc.buffer(d.removed), uint32_t(ranges.size()),
                                    ranges.data());
            });
        slots_in = sd.slots;
        out.removed = sd.removed;
    }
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
        uint32_t path_offset, write_empty;
    } gen_push{env.snap.scene_bounds.center(), env.snap.scene_radius, uint32_t(plan.emitters.size()), plan.paths,
               plan.seed, env.snap.ray_epsilon, 0, storage.has_slots() ? 1u : 0u};
    // The path ranges traced: all, or those of the emitters traced again.
    std::vector<std::pair<uint32_t, uint32_t>> path_ranges;
    if (only) {
        for (uint32_t e : *only)
            path_ranges.emplace_back(plan.emitters[e].first_path, plan.emitters[e].first_path + plan.emitters[e].path_count);
    } else {
        path_ranges.emplace_back(0, plan.paths);
    }
    const GenData& gd = g.add_pass<GenData>(
        "vpl-generate",
        [&](graph::Builder& b, GenData& d) {
            d.slots = b.write(slots_in.valid() ? slots_in
                                               : b.create_buffer("vpl.slots", {VkDeviceSize(slots) * sizeof(shared::Vpl)}),
                              Access::storage_write_compute);
            d.flags = b.write(flags_in.valid() ? flags_in : b.create_buffer("vpl.flags", {VkDeviceSize(slots) * 4}),
                              Access::storage_write_compute);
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
        [gen, gen_push, path_ranges](graph::PassContext& pc, const GenData& d) {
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
            for (const auto& [first, end] : path_ranges) {
                if (end <= first) continue;
                GenPush p = gen_push;
                p.path_offset = first;
                p.total_paths = end;
                cmd.push(p);
                cmd.dispatch_linear(end - first);
            }
        });
    counters = gd.counters;
    BufferHandle gen_slots = gd.slots;
    if (only) {
        std::vector<VkBufferCopy> back;   // the same ranges, slots -> added
        for (const VkBufferCopy& r : ranges) back.push_back({r.srcOffset, r.dstOffset, r.size});
        struct ChangedData {
            BufferHandle slots, added;
        };
        const ChangedData& xd = g.add_pass<ChangedData>(
            "vpl-changed",
            [&](graph::Builder& b, ChangedData& d) {
                d.slots = b.read(gen_slots, Access::transfer_src);
                d.added = b.write(b.create_buffer("vpl.added", {std::max<VkDeviceSize>(changed_bytes, 4)}),
                                  Access::transfer_dst);
            },
            [back](graph::PassContext& pc, const ChangedData& d) {
                if (!back.empty())
                    vkCmdCopyBuffer(pc.cmd().handle(), pc.buffer(d.slots), pc.buffer(d.added), uint32_t(back.size()),
                                    back.data());
            });
        gen_slots = xd.slots;
        out.added = xd.added;
    }

    struct CompactData {
        BufferHandle slots, flags, blocks, totals, vpls, count;
    };
    const uint32_t capacity = plan.capacity;
    const CompactData& cd = g.add_pass<CompactData>(
        "vpl-compact",
        [&](graph::Builder& b, CompactData& d) {
            d.slots = b.read(gen_slots, Access::storage_read_compute);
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
    if (storage.has_slots()) {   // kept for the next frame: the update reads them, and the states carry over
        g.export_resource(cd.slots);
        g.export_resource(cd.flags);
    }
    out.slots = cd.slots;
    out.flags = cd.flags;
    return out;
}

}  // namespace render::passes
