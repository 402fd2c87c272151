#include "render/passes/many_lights.h"

#include <algorithm>

#include "render/stage_buffer.h"
#include "render/vk/context.h"

namespace render::passes {
namespace {

bool same_vpls(const std::vector<shared::Vpl>& a, const std::vector<shared::Vpl>& b) {
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(shared::Vpl)) == 0);
}

// Uploads the members when they differ from what the buffer holds; returns whether it did.
// The member buffer's capacity for n members: the storage's own while it suffices, else doubled from it.
uint32_t member_capacity(const ManyLightStorage& s, uint32_t n) {
    if (s.vpls && s.capacity >= n) return s.capacity;
    uint32_t cap = std::max<uint32_t>(s.capacity, 64);
    while (cap < n) cap *= 2;
    return cap;
}
vk::BufferDesc members_desc(uint32_t capacity) {
    return {VkDeviceSize(capacity) * sizeof(shared::Vpl), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
            "many.vpls"};
}
const vk::BufferDesc k_count_desc{16, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu, "many.vpls.count"};
// Point lights fill volumes, not surfaces: more stored vertices per light than VPLs need.
constexpr double k_vertices_per_member = 4.0;

rt::Result<bool> upload_members(vk::Context& ctx, ManyLightStorage& s, const std::vector<shared::Vpl>& v) {
    if (s.valid && same_vpls(v, s.uploaded)) return false;
    const uint32_t n = static_cast<uint32_t>(v.size());
    if (!s.vpls || s.capacity < n) {
        s.capacity = member_capacity(s, n);
        GL_TRY_ASSIGN(s.vpls, vk::Buffer::create(ctx, members_desc(s.capacity)));
    }
    if (!s.count) {
        GL_TRY_ASSIGN(s.count, vk::Buffer::create(ctx, k_count_desc));
    }
    if (n) GL_TRY(vk::upload(ctx, s.vpls, v.data(), VkDeviceSize(n) * sizeof(shared::Vpl)));
    const uint32_t count[4] = {n, 0, 0, 0};
    GL_TRY(vk::upload(ctx, s.count, count, sizeof(count)));
    s.uploaded = v;
    s.valid = true;
    s.vpl_state = {};   // written by the host before this frame's submission
    s.count_state = {};
    return true;
}

}  // namespace

uint64_t many_light_memory_bytes(const ManyLightStorage& s) {
    return s.vpls.memory_bytes() + s.count.memory_bytes() + s.lgh.memory_bytes();
}

rt::Result<uint64_t> many_light_memory_after(vk::Context& ctx, const ManyLightStorage& s, uint32_t members,
                                             lgh::Accumulation acc) {
    const uint32_t cap = member_capacity(s, members);
    uint64_t bytes = 0;
    if (s.vpls && cap == s.capacity) {
        bytes += s.vpls.memory_bytes();
    } else {
        GL_TRY_ASSIGN(const VkDeviceSize b, vk::buffer_memory_bytes(ctx, members_desc(cap)));
        bytes += b;
    }
    if (s.count) {
        bytes += s.count.memory_bytes();
    } else {
        GL_TRY_ASSIGN(const VkDeviceSize b, vk::buffer_memory_bytes(ctx, k_count_desc));
        bytes += b;
    }
    if (s.lgh.holds(cap, acc)) return bytes + s.lgh.memory_bytes();
    GL_TRY_ASSIGN(const uint64_t l, s.lgh.memory_bytes_after(ctx, lgh::estimate_capacity(cap, acc, k_vertices_per_member)));
    return bytes + l;
}

SplatOptions many_light_splat_options(const FrameSnapshot& snap) {
    SplatOptions o = splat_options(snap);
    o.profile = shared::k_lgh_profile_isotropic;
    o.prefix = "many";
    o.interleave = 1;
    o.count = false;
    o.far_cull = true;   // the camera stands among the lights: many supports hold the eye
    o.shadow_samples = 0;
    if (snap.settings.boolean("direct.shadows"))
        o.shadow_samples = static_cast<uint32_t>(snap.settings.integer("shadow.samples"));
    return o;
}

rt::Result<ManyLightFrame> add_many_lights(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                           ManyLightStorage& storage, const lgh::ManyLights& members,
                                           BufferHandle& counters, bool count_overdraw) {
    if (members.empty()) return rt::Error{"many-lights: the frame has no many-light members"};
    ManyLightFrame f;
    f.members = static_cast<uint32_t>(members.members.size());
    GL_TRY_ASSIGN(const bool uploaded, upload_members(env.ctx, storage, lgh::many_light_vpls(env.snap, members)));

    f.vpls.vpls = import_buffer(g, "many.vpls", storage.vpls, storage.vpl_state);
    f.vpls.count = import_buffer(g, "many.vpls.count", storage.count, storage.count_state);
    f.vpls.generated = uploaded;
    f.vpls.capacity = storage.capacity;

    // The hierarchy: rebuilt when the members changed, the build settings changed or none was built yet.
    GL_TRY_ASSIGN(f.params, lgh::params_from_settings(env.snap.settings, env.snap.scene_radius));
    lgh::LghStorage& ls = storage.lgh;
    if (!uploaded && ls.built() && f.params == storage.lgh_params && ls.capacity().vpls >= storage.capacity) {
        f.lgh = lgh::import_lgh(g, ls);
    } else {
        if (!ls.holds(storage.capacity, f.params.accumulation))
            GL_TRY(ls.reserve(env.ctx, lgh::estimate_capacity(storage.capacity, f.params.accumulation,
                                                              k_vertices_per_member)));
        lgh::LghInput in;
        in.vpls = f.vpls.vpls;
        in.count = f.vpls.count;
        in.capacity = storage.capacity;
        in.pass_prefix = "many-";
        GL_TRY_ASSIGN(f.lgh, lgh::add_lgh_build(g, env, in, ls, f.params));
    }

    SplatOptions so = many_light_splat_options(env.snap);
    so.count = count_overdraw;
    GL_TRY_ASSIGN(f.splat, add_lgh_splat(g, env, gb, f.lgh, f.vpls, so));
    f.direct = f.splat.indirect;
    if (so.shadow_samples > 0) {
        GL_TRY_ASSIGN(f.shadow, add_shadow_trace(g, env, gb, f.lgh, f.splat, so, counters));
        GL_TRY_ASSIGN(f.direct, add_shadow_denoise(g, env, gb, f.splat.indirect, *f.shadow, k_shadow_denoise_steps,
                                                   so.prefix));
    }
    return f;
}

rt::Result<bool> end_many_lights(vk::Context& ctx, const graph::FrameGraph& g, ManyLightStorage& storage,
                                 const ManyLightFrame& f, bool want_lgh, FrameOutputs& out) {
    storage.vpl_state = g.final_state(f.vpls.vpls);
    storage.count_state = g.final_state(f.vpls.count);
    storage.lgh.end_frame(g, f.lgh.rebuilt);
    GL_TRY_ASSIGN(const shared::LghHeader hdr, storage.lgh.read_header(ctx));
    out.counters["many.members"] = f.members;
    out.counters["many.levels"] = hdr.levels;
    out.counters["many.grid_lights"] = hdr.lights;
    if (want_lgh && !hdr.overflow) {
        GL_TRY_ASSIGN(const std::vector<shared::GridLight> lights, storage.lgh.read_lights(ctx, hdr));
        out.buffers["many.lgh.lights"] = stage_buffer_of(lights);
        out.buffers["many.lgh.header"] = stage_buffer_of_value(hdr);
    }
    if (!f.lgh.rebuilt) {
        out.imported.push_back("many.lgh");
        return false;
    }
    storage.lgh_params = f.params;
    GL_TRY_ASSIGN(const bool refit, storage.lgh.fit(ctx, hdr));
    return refit && hdr.overflow;
}

}  // namespace render::passes
