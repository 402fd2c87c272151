#include "render/passes/lgh_splat.h"

#include <algorithm>

#include "render/vk/cmd.h"
#include "shared/lgh_shadow.h"
#include "shared/lgh_splat.h"

namespace render::passes {

SplatOptions splat_options(const FrameSnapshot& snap) {
    SplatOptions o;
    o.alpha = static_cast<float>(snap.settings.real("lgh.alpha"));
    o.min_level = static_cast<uint32_t>(snap.settings.integer("lgh.min_level"));
    o.eps = static_cast<float>(snap.settings.real("lgh.epsilon")) * snap.scene_radius;
    if (snap.settings.boolean("lgh.shadows")) o.shadow_samples = static_cast<uint32_t>(snap.settings.integer("shadow.samples"));
    o.shadow_min_level = static_cast<uint32_t>(snap.settings.integer("shadow.min_level"));
    o.shadow_jitter = static_cast<float>(snap.settings.real("shadow.jitter"));
    o.frame_seed = shared::shadow_frame_seed(snap.seed, static_cast<uint32_t>(snap.frame));
    o.reverse_order = snap.settings.boolean("debug.reverse_splat");
    o.interleave = static_cast<uint32_t>(snap.settings.integer("interleave"));
    o.tile_cull = snap.settings.boolean("lgh.tile_cull");
    return o;
}

shared::InterleaveLayout interleave_layout(const SplatOptions& o, uint32_t width, uint32_t height) {
    return shared::interleave_layout(o.interleave, width, height);
}

SplatPush splat_push(const SplatOptions& o, uint32_t width, uint32_t height) {
    const shared::InterleaveLayout il = interleave_layout(o, width, height);
    return SplatPush{o.alpha, o.eps * o.eps, o.min_level, width, o.shadow_samples, o.shadow_min_level,
                     o.shadow_jitter, o.frame_seed, il.n, il.tile_w, il.tile_h, height};
}

rt::Result<SplatOutputs> add_lgh_splat(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                       const lgh::LghHandles& lgh, const VplHandles& vpls,
                                       const SplatOptions& options) {
    GL_TRY_ASSIGN(const vk::Pipeline* args_pipe, env.pipelines.compute("splat/args.comp"));
    if (options.shadow_samples > shared::k_shadow_max_samples)
        return rt::Error{rt::str("shadow.samples: ", options.shadow_samples, " is over the most, ",
                                 shared::k_shadow_max_samples)};
    const uint32_t samples = options.shadow_samples;
    const uint32_t sum_targets = (samples + 3) / 4;
    const VkFormat f32x4 = VK_FORMAT_R32G32B32A32_SFLOAT;
    const bool far_cull = options.far_cull;
    // far_pass: 0 one draw of every light, 1 / 2 the near and far draws of far culling (splat.vert).
    auto graphics = [&](bool raw_vpls, uint32_t far_pass = 0) -> rt::Result<const vk::Pipeline*> {
        vk::GraphicsPipelineDesc d;
        d.vertex = "splat/splat.vert";
        d.fragment = options.count ? "splat/splat_count.frag" : "splat/splat.frag";
        if (sum_targets > 0)
            d.fragment = rt::str("splat/splat_select", sum_targets, options.count ? "_count" : "", ".frag");
        d.spec.set(0, raw_vpls ? 1u : 0u);
        d.spec.set(1, options.reverse_order ? 1u : 0u);
        d.spec.set(2, options.profile);
        d.spec.set(3, far_pass);
        d.color_targets = {{f32x4, vk::BlendMode::additive}};
        if (options.count) d.color_targets.push_back({f32x4, vk::BlendMode::additive});
        for (uint32_t t = 0; t < sum_targets; ++t) d.color_targets.push_back({f32x4, vk::BlendMode::additive});
        d.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;   // 6 vertices per light (splat/args.comp)
        // Read-only G-buffer depth: a quad at its sphere's near depth passes where the receiver is not in front.
        d.depth_format = VK_FORMAT_D32_SFLOAT;
        d.depth_test = true;
        d.depth_write = false;
        d.depth_compare = far_pass == 2 ? VK_COMPARE_OP_GREATER_OR_EQUAL : VK_COMPARE_OP_LESS_OR_EQUAL;
        d.depth_clamp = true;
        d.name = raw_vpls ? "lgh-splat:vpls" : "lgh-splat";
        return env.pipelines.graphics(rt::str(d.name, options.count ? ":count" : "", ":select", sum_targets,
                                              options.reverse_order ? ":reverse" : "",
                                              options.profile == shared::k_lgh_profile_isotropic ? ":isotropic" : "",
                                              far_pass ? rt::str(":far", far_pass) : std::string()),
                                      d);
    };
    GL_TRY_ASSIGN(const vk::Pipeline* light_pipe, graphics(false, far_cull ? 1u : 0u));
    const vk::Pipeline* far_pipe = nullptr;
    if (far_cull) {
        GL_TRY_ASSIGN(far_pipe, graphics(false, 2u));
    }
    const vk::Pipeline* vpl_pipe = nullptr;
    if (options.min_level == 0) {
        GL_TRY_ASSIGN(vpl_pipe, graphics(true));
    }
    const bool tile_cull = options.tile_cull;
    auto quads_pipeline = [&](bool raw_vpls) {
        const char* shader = tile_cull ? "splat/quads_tiles.comp" : "splat/quads.comp";
        vk::ComputePipelineDesc d{shader};
        d.spec.set(0, raw_vpls ? 1u : 0u);
        return env.pipelines.compute(rt::str(shader, raw_vpls ? ":vpls" : ""), d);
    };
    GL_TRY_ASSIGN(const vk::Pipeline* quad_pipe, quads_pipeline(false));
    const vk::Pipeline* vpl_quad_pipe = nullptr;
    if (options.min_level == 0) {
        GL_TRY_ASSIGN(vpl_quad_pipe, quads_pipeline(true));
    }

    // Draw arguments from the header and the VPL count, on the GPU.
    struct ArgsData {
        BufferHandle header, count, args;
    };
    const uint32_t vpl_capacity = vpls.capacity;
    const uint32_t light_capacity = lgh.light_capacity;
    // The splat's images: the screen, or the de-interleaved image (n ceil(W/n) x n ceil(H/n)) when interleaving.
    const shared::InterleaveLayout il = interleave_layout(options, g.output_width(), g.output_height());
    const bool tiled = il.n > 1;
    const uint32_t fb_w = shared::interleave_image_width(il), fb_h = shared::interleave_image_height(il);
    const graph::ImageSize fb_size = tiled ? graph::ImageSize::absolute(fb_w, fb_h) : graph::ImageSize::rel(1.0f);
    const ArgsData& a = g.add_pass<ArgsData>(
        prefixed_pass(options, "lgh-splat-args"),
        [&](graph::Builder& b, ArgsData& d) {
            d.header = b.read(lgh.header, Access::storage_read_compute);
            d.count = b.read(vpls.count, Access::storage_read_compute);
            d.args = b.write(b.create_buffer(prefixed_resource(options, "lgh.splat.args"), {32}), Access::storage_write_compute);
        },
        [args_pipe, min_level = options.min_level, vpl_capacity, light_capacity](graph::PassContext& pc,
                                                                                 const ArgsData& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*args_pipe);
            cmd.bindings(vk::Bindings()
                             .buffer(0, pc.buffer(d.header))
                             .buffer(1, pc.buffer(d.count))
                             .buffer(2, pc.buffer(d.args)));
            struct { uint32_t min_level, vpl_capacity, light_capacity; } push{min_level, vpl_capacity, light_capacity};
            cmd.push(push);
            cmd.dispatch(1);
        });

    // The receivers' bounding box per tile of the splat's image (shaders/splat/tiles.comp).
    const glm::uvec2 tile_grid = shared::splat_tile_grid(glm::uvec2(fb_w, fb_h));
    struct TileData {
        BufferHandle tiles;
        ImageHandle position;
    };
    BufferHandle tiles;
    if (tile_cull) {
        GL_TRY_ASSIGN(const vk::Pipeline* tiles_pipe, env.pipelines.compute("splat/tiles.comp"));
        const TileData& t = g.add_pass<TileData>(
            prefixed_pass(options, "lgh-splat-tiles"),
            [&](graph::Builder& b, TileData& d) {
                d.position = b.read(gb.position, Access::storage_read_compute);
                d.tiles = b.write(b.create_buffer(prefixed_resource(options, "lgh.splat.tiles"),
                                                  {VkDeviceSize(tile_grid.x) * tile_grid.y * sizeof(shared::SplatTile)}),
                                  Access::storage_write_compute);
            },
            [tiles_pipe, fb_w, tile_grid](graph::PassContext& pc, const TileData& d) {
                vk::Cmd& cmd = pc.cmd();
                cmd.bind(*tiles_pipe);
                cmd.bindings(vk::Bindings().storage_image(0, pc.view(d.position)).buffer(1, pc.buffer(d.tiles)));
                cmd.dispatch((fb_w + 63) / 64, tile_grid.y);   // 64 pixel columns of one tile row per workgroup
            });
        tiles = t.tiles;
    }

    // Every light's screen quad, once per light (shaders/splat/quads.comp), for the vertex shader to pick corners from.
    struct QuadData {
        BufferHandle frame, header, lights, vpls, count, tiles, quads, vpl_quads;
    };
    const SceneHandles sh = env.h;
    const bool raw = options.min_level == 0;
    const QuadData& q = g.add_pass<QuadData>(
        prefixed_pass(options, "lgh-splat-quads"),
        [&](graph::Builder& b, QuadData& d) {
            d.frame = b.read(sh.frame, Access::storage_read_compute);
            d.header = b.read(lgh.header, Access::storage_read_compute);
            d.lights = b.read(lgh.lights, Access::storage_read_compute);
            d.vpls = b.read(vpls.vpls, Access::storage_read_compute);
            d.count = b.read(vpls.count, Access::storage_read_compute);
            if (tile_cull) d.tiles = b.read(tiles, Access::storage_read_compute);
            const VkDeviceSize quad = sizeof(shared::SplatQuad);
            d.quads = b.write(b.create_buffer(prefixed_resource(options, "lgh.splat.quads"),
                                              {quad * std::max(light_capacity, 1u)}),
                              Access::storage_write_compute);
            if (raw)
                d.vpl_quads = b.write(b.create_buffer(prefixed_resource(options, "lgh.splat.vpl_quads"),
                                                      {quad * std::max(vpl_capacity, 1u)}),
                                      Access::storage_write_compute);
        },
        [quad_pipe, vpl_quad_pipe, options, il, light_capacity, vpl_capacity](graph::PassContext& pc,
                                                                              const QuadData& d) {
            vk::Cmd& cmd = pc.cmd();
            struct {
                float alpha;
                uint32_t min_level, capacity, interleave, width, height, tile_w, tile_h;
            } push{options.alpha, options.min_level, 0, il.n, il.width, il.height, il.tile_w, il.tile_h};
            auto run = [&](const vk::Pipeline& p, BufferHandle out, uint32_t capacity) {
                cmd.bind(p);
                vk::Bindings bd;
                bd.buffer(0, pc.buffer(d.frame))
                    .buffer(1, pc.buffer(d.header))
                    .buffer(2, pc.buffer(d.lights))
                    .buffer(3, pc.buffer(d.vpls))
                    .buffer(4, pc.buffer(d.count))
                    .buffer(5, pc.buffer(out));
                if (options.tile_cull) bd.buffer(6, pc.buffer(d.tiles));
                cmd.bindings(bd);
                push.capacity = capacity;
                cmd.push(push);
                cmd.dispatch_linear(capacity);
            };
            run(*quad_pipe, d.quads, light_capacity);
            if (vpl_quad_pipe) run(*vpl_quad_pipe, d.vpl_quads, vpl_capacity);
        });

    // The race's slots start at ~0 (no candidate).
    struct ClearData {
        BufferHandle slots;
    };
    BufferHandle slots;
    if (samples > 0) {
        const VkDeviceSize bytes = VkDeviceSize(fb_w) * fb_h * samples * 8;
        const ClearData& c = g.add_pass<ClearData>(
            prefixed_pass(options, "shadow-clear"),
            [&](graph::Builder& b, ClearData& d) {
                d.slots = b.write(b.create_buffer(prefixed_resource(options, "shadow.slots"), {bytes}), Access::transfer_dst);
            },
            [](graph::PassContext& pc, const ClearData& d) { pc.cmd().fill_buffer(pc.buffer(d.slots), 0xffffffffu); });
        slots = c.slots;
    }

    struct SplatData {
        ImageHandle position, normal, albedo, depth, out, overdraw;
        ImageHandle sums[4];
        BufferHandle header, lights, vpls, args, slots, quads, vpl_quads;
    };
    const bool count = options.count;
    const SplatData& s = g.add_pass<SplatData>(
        prefixed_pass(options, "lgh-splat"),
        [&](graph::Builder& b, SplatData& d) {
            d.position = b.read(gb.position, Access::storage_read_fragment);
            d.normal = b.read(gb.normal, Access::storage_read_fragment);
            d.albedo = b.read(gb.albedo, Access::storage_read_fragment);
            d.depth = b.read(gb.depth, Access::depth_read);
            d.out = b.write(b.create_image(prefixed_resource(options, tiled ? "interleave.tiles.splat" : "indirect.unshadowed"),
                                          {f32x4, fb_size}),
                            Access::color_blend);
            if (count) d.overdraw = b.write(b.create_image(prefixed_resource(options, "lgh.overdraw"), {f32x4, fb_size}), Access::color_blend);
            for (uint32_t t = 0; t < sum_targets; ++t)
                d.sums[t] = b.write(b.create_image(prefixed_resource(options, rt::str("shadow.sums.", t)), {f32x4, fb_size}), Access::color_blend);
            if (samples > 0) d.slots = b.write(slots, Access::storage_read_write_fragment);
            d.header = b.read(lgh.header, Access::storage_read_vertex);
            d.lights = b.read(lgh.lights, Access::storage_read_fragment);
            d.vpls = b.read(vpls.vpls, Access::storage_read_fragment);
            d.quads = b.read(q.quads, Access::storage_read_vertex);
            if (raw) d.vpl_quads = b.read(q.vpl_quads, Access::storage_read_vertex);
            d.args = b.read(a.args, Access::indirect);
        },
        [light_pipe, far_pipe, vpl_pipe, count, options, sum_targets, fb_w, fb_h](graph::PassContext& pc,
                                                                                 const SplatData& d) {
            vk::Cmd& cmd = pc.cmd();
            const VkExtent2D screen = pc.output_size();
            const VkExtent2D ext{fb_w, fb_h};
            VkClearValue zero{};
            std::vector<VkRenderingAttachmentInfo> colors = {pc.attachment(d.out, VK_ATTACHMENT_LOAD_OP_CLEAR, zero)};
            if (count) colors.push_back(pc.attachment(d.overdraw, VK_ATTACHMENT_LOAD_OP_CLEAR, zero));
            for (uint32_t t = 0; t < sum_targets; ++t)
                colors.push_back(pc.attachment(d.sums[t], VK_ATTACHMENT_LOAD_OP_CLEAR, zero));
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, ext};
            ri.layerCount = 1;
            ri.colorAttachmentCount = static_cast<uint32_t>(colors.size());
            ri.pColorAttachments = colors.data();
            VkRenderingAttachmentInfo depth = pc.attachment(d.depth, VK_ATTACHMENT_LOAD_OP_LOAD);
            depth.storeOp = VK_ATTACHMENT_STORE_OP_NONE;   // read-only: nothing to store
            ri.pDepthAttachment = &depth;
            cmd.begin_rendering(ri);
            const SplatPush push = splat_push(options, screen.width, screen.height);
            auto draw = [&](const vk::Pipeline& p, VkDeviceSize offset, BufferHandle quads) {
                cmd.bind(p);
                cmd.set_viewport_scissor(0, 0, ext.width, ext.height);
                vk::Bindings bd;
                bd.buffer(1, pc.buffer(d.header))
                    .buffer(2, pc.buffer(d.lights))
                    .buffer(3, pc.buffer(d.vpls))
                    .storage_image(4, pc.view(d.position))
                    .storage_image(5, pc.view(d.normal))
                    .storage_image(6, pc.view(d.albedo))
                    .buffer(8, pc.buffer(quads));
                if (sum_targets > 0) bd.buffer(7, pc.buffer(d.slots));
                cmd.bindings(bd);
                cmd.push(push);
                cmd.draw_indirect(pc.buffer(d.args), offset);
            };
            draw(*light_pipe, 0, d.quads);
            if (far_pipe) draw(*far_pipe, 0, d.quads);
            if (vpl_pipe) draw(*vpl_pipe, 16, d.vpl_quads);
            cmd.end_rendering();
        });
    SplatOutputs out;
    out.indirect = s.out;
    out.overdraw = s.overdraw;
    out.slots = s.slots;
    for (uint32_t t = 0; t < sum_targets; ++t) out.sums.push_back(s.sums[t]);
    return out;
}

OverdrawStats overdraw_stats(const rt::Image& overdraw, const rt::Image& position) {
    OverdrawStats st;
    std::vector<float> blended, rasterised;
    const size_t n = size_t(overdraw.width) * overdraw.height;
    for (size_t i = 0; i < n && i * 4 + 3 < position.rgba.size(); ++i) {
        if (!(position.rgba[i * 4 + 3] > 0.0f)) continue;
        blended.push_back(overdraw.rgba[i * 4 + 0]);
        rasterised.push_back(overdraw.rgba[i * 4 + 1]);
    }
    st.pixels = blended.size();
    if (blended.empty()) return st;
    auto summarise = [](std::vector<float>& v, double& mean, double& p95, double& mx) {
        double sum = 0;
        for (float x : v) sum += x;
        mean = sum / double(v.size());
        const size_t k = std::min(v.size() - 1, size_t(0.95 * double(v.size())));
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(k), v.end());
        p95 = v[k];
        mx = *std::max_element(v.begin(), v.end());
    };
    summarise(blended, st.mean_blended, st.p95_blended, st.max_blended);
    summarise(rasterised, st.mean_rasterised, st.p95_rasterised, st.max_rasterised);
    return st;
}

}  // namespace render::passes
