#include "render/passes/temporal.h"

#include "render/vk/cmd.h"
#include "render/vk/context.h"

namespace render::passes {

namespace {
// The history images: written and read by the passes, cleared and downloaded by transfers.
constexpr VkImageUsageFlags k_history_usage =
    VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
constexpr VkFormat k_f32x4 = VK_FORMAT_R32G32B32A32_SFLOAT;
}  // namespace

TemporalOptions temporal_options(const FrameSnapshot& snap) {
    TemporalOptions o;
    const rt::Settings& s = snap.settings;
    const std::string mode = s.choice("temporal");
    o.enabled = mode == "on" || (mode == "auto" && snap.frame > 0);
    o.params.depth_threshold = float(s.real("temporal.depth_threshold"));
    o.params.normal_threshold = float(s.real("temporal.normal_threshold"));
    o.params.clamp_gamma = float(s.real("temporal.clamp"));
    o.params.light_threshold = float(s.real("temporal.light_threshold"));
    o.params.max_history = uint32_t(s.integer("temporal.max_history"));
    o.params.fix_frames = uint32_t(s.integer("temporal.fix_frames"));
    o.indirect = s.boolean("temporal.indirect");
    return o;
}

uint64_t TemporalHistory::memory_bytes() const {
    return s_.memory_bytes() + u_.memory_bytes() + surface_.memory_bytes() + state_.memory_bytes() +
           indirect_.memory_bytes();
}

rt::Result<uint64_t> TemporalHistory::memory_bytes_after(vk::Context& ctx, uint32_t w, uint32_t h, bool indirect) const {
    const bool kept = w == width_ && h == height_;
    uint64_t bytes = 0;
    if (kept) {
        bytes = s_.memory_bytes() + u_.memory_bytes() + surface_.memory_bytes() + state_.memory_bytes();
    } else {   // two images (this frame's and last frame's) per history
        GL_TRY_ASSIGN(const VkDeviceSize f, vk::image_memory_bytes(ctx, {k_f32x4, w, h, k_history_usage, "temporal"}));
        GL_TRY_ASSIGN(const VkDeviceSize u, vk::image_memory_bytes(ctx, {VK_FORMAT_R32G32B32A32_UINT, w, h,
                                                                         k_history_usage, "temporal.state"}));
        bytes = 2 * (3 * f + u);
    }
    // The final indirect's images are kept unless reserve_indirect() recreates them at the new size.
    if (!indirect || (indirect_width_ == w && indirect_height_ == h)) return bytes + indirect_.memory_bytes();
    GL_TRY_ASSIGN(const VkDeviceSize f, vk::image_memory_bytes(ctx, {k_f32x4, w, h, k_history_usage, "temporal.indirect"}));
    return bytes + 2 * f;
}

rt::Status TemporalHistory::reserve(vk::Context& ctx, uint32_t w, uint32_t h) {
    if (w == width_ && h == height_) return {};
    GL_TRY_ASSIGN(s_, graph::PersistentImage::create(ctx, {k_f32x4, w, h, k_history_usage, "temporal.s"}));
    GL_TRY_ASSIGN(u_, graph::PersistentImage::create(ctx, {k_f32x4, w, h, k_history_usage, "temporal.u"}));
    GL_TRY_ASSIGN(surface_, graph::PersistentImage::create(ctx, {k_f32x4, w, h, k_history_usage, "temporal.surface"}));
    GL_TRY_ASSIGN(state_, graph::PersistentImage::create(ctx, {VK_FORMAT_R32G32B32A32_UINT, w, h, k_history_usage, "temporal.state"}));
    width_ = w;
    height_ = h;
    written_last_frame_ = false;
    indirect_written_last_frame_ = false;
    return {};
}

rt::Status TemporalHistory::reserve_indirect(vk::Context& ctx) {
    if (indirect_width_ == width_ && indirect_height_ == height_) return {};
    GL_TRY_ASSIGN(indirect_, graph::PersistentImage::create(
                                 ctx, {k_f32x4, width_, height_, k_history_usage, "temporal.indirect"}));
    indirect_width_ = width_;
    indirect_height_ = height_;
    indirect_written_last_frame_ = false;
    return {};
}

graph::PersistentImage::Handles TemporalHistory::import_indirect(graph::FrameGraph& g) {
    return indirect_.import_into(g, "temporal.indirect");
}

TemporalHistory::Imported TemporalHistory::import_into(graph::FrameGraph& g) {
    return {s_.import_into(g, "temporal.s"), u_.import_into(g, "temporal.u"),
            surface_.import_into(g, "temporal.surface"), state_.import_into(g, "temporal.state")};
}

void TemporalHistory::end_frame(const graph::FrameGraph& g, bool filtered, bool filtered_indirect) {
    if (filtered) {
        s_.end_frame(g);
        u_.end_frame(g);
        surface_.end_frame(g);
        state_.end_frame(g);
    }
    if (filtered_indirect) indirect_.end_frame(g);
    written_last_frame_ = filtered && g.compiled();
    indirect_written_last_frame_ = written_last_frame_ && filtered_indirect;
}

rt::Result<std::vector<uint8_t>> TemporalHistory::download(vk::Context& ctx, const std::string& name,
                                                           VkFormat& format) const {
    const graph::PersistentImage* h = name == "temporal.s"         ? &s_
                                      : name == "temporal.u"       ? &u_
                                      : name == "temporal.surface" ? &surface_
                                      : name == "temporal.state"   ? &state_
                                      : name == "temporal.indirect" ? &indirect_
                                                                   : nullptr;
    if (!h) return rt::Error{rt::str("temporal: no history image '", name, "'")};
    if (!(h == &indirect_ ? indirect_written_last_frame_ : written_last_frame_)) return rt::Error{rt::str("temporal: '", name, "' was not written by the last frame")};
    const graph::ResourceState st = h->previous().state;   // after end_frame the just-written image is "previous"
    format = h->previous_image().format();
    return vk::download_image(ctx, h->previous_image(), st.layout, st.stage, st.access);
}

rt::Result<TemporalImages> add_temporal(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, ImageHandle splat,
                                      const ShadowImages& su, TemporalHistory& history, const TemporalOptions& options, bool lights_changed) {
    GL_TRY_ASSIGN(const vk::Pipeline* p, env.pipelines.compute("temporal/temporal.comp"));
    GL_TRY(history.reserve(env.ctx, g.output_width(), g.output_height()));
    shared::TemporalParams tp = options.params;
    tp.lights_changed = lights_changed ? 1u : 0u;
    tp.history_valid = history.valid() ? 1u : 0u;
    tp.width = g.output_width();
    tp.height = g.output_height();
    const TemporalHistory::Imported h = history.import_into(g);
    struct Data {
        BufferHandle frame;
        ImageHandle splat, s, u, ids, position, normal, motion, prev_s, prev_u, prev_surface, prev_state;
        ImageHandle out_s, out_u, out_surface, out_state;
    };
    const Data& d = g.add_pass<Data>(
        "temporal",
        [&](graph::Builder& b, Data& d) {
            d.frame = b.read(env.h.frame, Access::storage_read_compute);
            d.splat = b.read(splat, Access::storage_read_compute);
            d.s = b.read(su.s, Access::storage_read_compute);
            d.u = b.read(su.u, Access::storage_read_compute);
            d.ids = b.read(gb.ids, Access::storage_read_compute);
            d.position = b.read(gb.position, Access::storage_read_compute);
            d.normal = b.read(gb.normal, Access::storage_read_compute);
            d.motion = b.read(gb.motion, Access::storage_read_compute);
            d.prev_s = b.read(h.s.previous, Access::storage_read_compute);
            d.prev_u = b.read(h.u.previous, Access::storage_read_compute);
            d.prev_surface = b.read(h.surface.previous, Access::storage_read_compute);
            d.prev_state = b.read(h.state.previous, Access::storage_read_compute);
            d.out_s = b.write(h.s.current, Access::storage_write_compute);
            d.out_u = b.write(h.u.current, Access::storage_write_compute);
            d.out_surface = b.write(h.surface.current, Access::storage_write_compute);
            d.out_state = b.write(h.state.current, Access::storage_write_compute);
        },
        [p, tp](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            cmd.bindings(vk::Bindings()
                             .buffer(0, pc.buffer(d.frame))
                             .storage_image(1, pc.view(d.s))
                             .storage_image(2, pc.view(d.u))
                             .storage_image(3, pc.view(d.ids))
                             .storage_image(4, pc.view(d.position))
                             .storage_image(5, pc.view(d.normal))
                             .storage_image(6, pc.view(d.motion))
                             .storage_image(7, pc.view(d.prev_s))
                             .storage_image(8, pc.view(d.prev_u))
                             .storage_image(9, pc.view(d.prev_surface))
                             .storage_image(10, pc.view(d.prev_state))
                             .storage_image(11, pc.view(d.out_s))
                             .storage_image(12, pc.view(d.out_u))
                             .storage_image(13, pc.view(d.out_surface))
                             .storage_image(14, pc.view(d.out_state))
                             .storage_image(15, pc.view(d.splat)));
            cmd.push(tp);
            cmd.dispatch_threads(tp.width, tp.height);
        });
    return TemporalImages{d.out_s, d.out_u, d.out_state, h.surface.previous, h.state.previous};
}

rt::Result<ImageHandle> add_temporal_indirect(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, ImageHandle indirect,
                                              const TemporalImages& ti, TemporalHistory& history,
                                              const TemporalOptions& options) {
    GL_TRY_ASSIGN(const vk::Pipeline* p, env.pipelines.compute("temporal/temporal_indirect.comp"));
    GL_TRY(history.reserve_indirect(env.ctx));
    shared::TemporalParams tp = options.params;
    tp.history_valid = history.indirect_valid() ? 1u : 0u;
    tp.width = g.output_width();
    tp.height = g.output_height();
    const graph::PersistentImage::Handles h = history.import_indirect(g);
    struct Data {
        ImageHandle indirect, ids, normal, motion, state, prev_surface, prev_state, prev_indirect, out;
    };
    const Data& d = g.add_pass<Data>(
        "temporal-indirect",
        [&](graph::Builder& b, Data& d) {
            d.indirect = b.read(indirect, Access::storage_read_compute);
            d.ids = b.read(gb.ids, Access::storage_read_compute);
            d.normal = b.read(gb.normal, Access::storage_read_compute);
            d.motion = b.read(gb.motion, Access::storage_read_compute);
            d.state = b.read(ti.state, Access::storage_read_compute);
            d.prev_surface = b.read(ti.prev_surface, Access::storage_read_compute);
            d.prev_state = b.read(ti.prev_state, Access::storage_read_compute);
            d.prev_indirect = b.read(h.previous, Access::storage_read_compute);
            d.out = b.write(h.current, Access::storage_write_compute);
        },
        [p, tp](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            cmd.bindings(vk::Bindings()
                             .storage_image(0, pc.view(d.indirect))
                             .storage_image(1, pc.view(d.ids))
                             .storage_image(2, pc.view(d.normal))
                             .storage_image(3, pc.view(d.motion))
                             .storage_image(4, pc.view(d.state))
                             .storage_image(5, pc.view(d.prev_surface))
                             .storage_image(6, pc.view(d.prev_state))
                             .storage_image(7, pc.view(d.prev_indirect))
                             .storage_image(8, pc.view(d.out)));
            cmd.push(tp);
            cmd.dispatch_threads(tp.width, tp.height);
        });
    return d.out;
}

}  // namespace render::passes
