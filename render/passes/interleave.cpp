#include "render/passes/interleave.h"

#include "render/vk/cmd.h"
#include "runtime/settings.h"

namespace render::passes {

namespace {

constexpr VkFormat k_f32x4 = VK_FORMAT_R32G32B32A32_SFLOAT;

double setting_or(const rt::Settings& s, const char* key, double fallback) {
    return rt::find_setting(key) ? s.real(key) : fallback;
}

rt::Status check_count(const char* pass, size_t images, size_t names) {
    if (images == 0 || images > 3 || names != images)
        return rt::Error{rt::str(pass, ": takes 1 to 3 images and as many names (got ", images, " images, ", names,
                                 " names)")};
    return {};
}

}  // namespace

InterleaveFilterOptions interleave_filter_options(const FrameSnapshot& snap) {
    InterleaveFilterOptions o;
    o.depth_threshold = float(setting_or(snap.settings, "interleave.depth_threshold", o.depth_threshold));
    o.normal_threshold = float(setting_or(snap.settings, "interleave.normal_threshold", o.normal_threshold));
    return o;
}

rt::Result<GBuffer> add_deinterleave(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                     const shared::InterleaveLayout& layout) {
    vk::GraphicsPipelineDesc pd;
    pd.vertex = "interleave/fullscreen.vert";
    pd.fragment = "interleave/deinterleave.frag";
    pd.color_targets = {{k_f32x4, vk::BlendMode::none}, {k_f32x4, vk::BlendMode::none},
                        {k_f32x4, vk::BlendMode::none}, {k_f32x4, vk::BlendMode::none}};
    pd.depth_format = VK_FORMAT_D32_SFLOAT;
    pd.depth_test = true;
    pd.depth_write = true;
    pd.depth_compare = VK_COMPARE_OP_ALWAYS;
    pd.name = "interleave-gbuffer";
    GL_TRY_ASSIGN(const vk::Pipeline* pipe, env.pipelines.graphics(pd.name, pd));
    const uint32_t w = shared::interleave_image_width(layout), h = shared::interleave_image_height(layout);
    const graph::ImageSize size = graph::ImageSize::absolute(w, h);
    struct Data {
        ImageHandle position, normal, albedo, motion, depth;
        ImageHandle out_position, out_normal, out_albedo, out_motion, out_depth;
    };
    const Data& d = g.add_pass<Data>(
        "interleave-gbuffer",
        [&](graph::Builder& b, Data& d) {
            d.position = b.read(gb.position, Access::storage_read_fragment);
            d.normal = b.read(gb.normal, Access::storage_read_fragment);
            d.albedo = b.read(gb.albedo, Access::storage_read_fragment);
            d.motion = b.read(gb.motion, Access::storage_read_fragment);
            d.depth = b.read(gb.depth, Access::sampled_fragment);
            d.out_position = b.write(b.create_image("interleave.gbuffer.position", {k_f32x4, size}), Access::color_write);
            d.out_normal = b.write(b.create_image("interleave.gbuffer.normal", {k_f32x4, size}), Access::color_write);
            d.out_albedo = b.write(b.create_image("interleave.gbuffer.albedo", {k_f32x4, size}), Access::color_write);
            d.out_motion = b.write(b.create_image("interleave.gbuffer.motion", {k_f32x4, size}), Access::color_write);
            d.out_depth = b.write(b.create_image("interleave.gbuffer.depth", {VK_FORMAT_D32_SFLOAT, size}),
                                  Access::depth_write);
        },
        [pipe, layout, w, h](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            std::vector<VkRenderingAttachmentInfo> colors = {
                pc.attachment(d.out_position, VK_ATTACHMENT_LOAD_OP_DONT_CARE),
                pc.attachment(d.out_normal, VK_ATTACHMENT_LOAD_OP_DONT_CARE),
                pc.attachment(d.out_albedo, VK_ATTACHMENT_LOAD_OP_DONT_CARE),
                pc.attachment(d.out_motion, VK_ATTACHMENT_LOAD_OP_DONT_CARE)};
            VkRenderingAttachmentInfo depth = pc.attachment(d.out_depth, VK_ATTACHMENT_LOAD_OP_DONT_CARE);
            VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
            ri.renderArea = {{0, 0}, {w, h}};
            ri.layerCount = 1;
            ri.colorAttachmentCount = static_cast<uint32_t>(colors.size());
            ri.pColorAttachments = colors.data();
            ri.pDepthAttachment = &depth;
            cmd.begin_rendering(ri);
            cmd.bind(*pipe);
            cmd.set_viewport_scissor(0, 0, w, h);
            cmd.bindings(vk::Bindings()
                             .storage_image(0, pc.view(d.position))
                             .storage_image(1, pc.view(d.normal))
                             .storage_image(2, pc.view(d.albedo))
                             .storage_image(3, pc.view(d.motion))
                             .texture(4, pc.view(d.depth), pc.layout(d.depth)));
            struct { uint32_t n, width, height, tile_w, tile_h; } push{layout.n, layout.width, layout.height,
                                                                       layout.tile_w, layout.tile_h};
            cmd.push(push);
            cmd.draw(3);
            cmd.end_rendering();
        });
    GBuffer out;
    out.position = d.out_position;
    out.normal = d.out_normal;
    out.albedo = d.out_albedo;
    out.motion = d.out_motion;
    out.depth = d.out_depth;
    return out;
}

rt::Result<std::vector<ImageHandle>> add_reinterleave(graph::FrameGraph& g, PassEnv& env,
                                                      const shared::InterleaveLayout& layout,
                                                      const std::vector<ImageHandle>& tiles,
                                                      const std::vector<std::string>& names,
                                                      const std::string& pass) {
    GL_TRY(check_count(pass.c_str(), tiles.size(), names.size()));
    GL_TRY_ASSIGN(const vk::Pipeline* p, env.pipelines.compute("interleave/reinterleave.comp"));
    struct Data {
        ImageHandle in[3], out[3];
        uint32_t count = 0;
    };
    const Data& d = g.add_pass<Data>(
        pass,
        [&](graph::Builder& b, Data& d) {
            d.count = uint32_t(tiles.size());
            for (uint32_t i = 0; i < d.count; ++i) {
                d.in[i] = b.read(tiles[i], Access::storage_read_compute);
                d.out[i] = b.write(b.create_image(names[i], {k_f32x4}), Access::storage_write_compute);
            }
        },
        [p, layout](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            auto at = [&](const ImageHandle* h, uint32_t i) { return pc.view(h[i < d.count ? i : 0]); };
            cmd.bindings(vk::Bindings()
                             .storage_image(0, at(d.in, 0))
                             .storage_image(1, at(d.in, 1))
                             .storage_image(2, at(d.in, 2))
                             .storage_image(3, at(d.out, 0))
                             .storage_image(4, at(d.out, 1))
                             .storage_image(5, at(d.out, 2)));
            struct { uint32_t n, width, height, tile_w, tile_h, count; } push{
                layout.n, layout.width, layout.height, layout.tile_w, layout.tile_h, d.count};
            cmd.push(push);
            cmd.dispatch_threads(layout.width, layout.height);
        });
    return std::vector<ImageHandle>(d.out, d.out + d.count);
}

rt::Result<std::vector<ImageHandle>> add_interleave_filter(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                                           const std::vector<ImageHandle>& images,
                                                           const std::vector<std::string>& names,
                                                           const InterleaveFilterOptions& options) {
    GL_TRY(check_count("interleave-filter", images.size(), names.size()));
    GL_TRY_ASSIGN(const vk::Pipeline* p, env.pipelines.compute("interleave/filter.comp"));
    struct Data {
        ImageHandle in[3], tmp[3], out[3];
        ImageHandle position, normal, motion, albedo;
        uint32_t count = 0;
    };
    const Data& d = g.add_pass<Data>(
        "interleave-filter",
        [&](graph::Builder& b, Data& d) {
            d.count = uint32_t(images.size());
            for (uint32_t i = 0; i < d.count; ++i) {
                d.in[i] = b.read(images[i], Access::storage_read_compute);
                d.tmp[i] = b.write(b.create_image(names[i] + ".rows", {k_f32x4}), Access::storage_read_write_compute);
                d.out[i] = b.write(b.create_image(names[i], {k_f32x4}), Access::storage_write_compute);
            }
            d.position = b.read(gb.position, Access::storage_read_compute);
            d.normal = b.read(gb.normal, Access::storage_read_compute);
            d.motion = b.read(gb.motion, Access::storage_read_compute);
            d.albedo = b.read(gb.albedo, Access::storage_read_compute);
        },
        [p, options](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            const VkExtent2D ext = pc.output_size();
            for (uint32_t axis = 0; axis < 2; ++axis) {
                if (axis == 1)
                    cmd.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT);
                const ImageHandle* src = axis == 0 ? d.in : d.tmp;
                const ImageHandle* dst = axis == 0 ? d.tmp : d.out;
                auto at = [&](const ImageHandle* h, uint32_t i) { return pc.view(h[i < d.count ? i : 0]); };
                cmd.bindings(vk::Bindings()
                                 .storage_image(0, at(src, 0))
                                 .storage_image(1, at(src, 1))
                                 .storage_image(2, at(src, 2))
                                 .storage_image(3, at(dst, 0))
                                 .storage_image(4, at(dst, 1))
                                 .storage_image(5, at(dst, 2))
                                 .storage_image(6, pc.view(d.position))
                                 .storage_image(7, pc.view(d.normal))
                                 .storage_image(8, pc.view(d.motion))
                                 .storage_image(9, pc.view(d.albedo)));
                struct { uint32_t axis, width, height, count; float depth_threshold, normal_threshold; } push{
                    axis, ext.width, ext.height, d.count, options.depth_threshold, options.normal_threshold};
                cmd.push(push);
                cmd.dispatch_threads(ext.width, ext.height);
            }
        });
    return std::vector<ImageHandle>(d.out, d.out + d.count);
}

}  // namespace render::passes
