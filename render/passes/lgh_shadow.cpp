#include "render/passes/lgh_shadow.h"

#include "render/vk/cmd.h"

namespace render::passes {

rt::Result<ShadowImages> add_shadow_trace(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                          const lgh::LghHandles& lgh, const SplatOutputs& splat,
                                          const SplatOptions& options, BufferHandle& counters) {
    if (splat.sums.empty()) return rt::Error{"shadow-trace: the splat chose no shadow samples (shadow.samples = 0)"};
    vk::ComputePipelineDesc desc{"shadow/trace.comp"};
    desc.spec.set(0, options.profile);
    GL_TRY_ASSIGN(const vk::Pipeline* p,
                  env.pipelines.compute(options.profile == shared::k_lgh_profile_isotropic ? "shadow/trace.comp:isotropic"
                                                                                          : "shadow/trace.comp",
                                        desc));
    struct Data {
        ImageHandle position, normal, albedo, s, u;
        ImageHandle sums[4];
        BufferHandle frame, header, lights, slots, bvh, counters;
    };
    const SceneHandles sh = env.h;
    const size_t n = splat.sums.size();
    // In de-interleaved space when interleaving (gb is then the de-interleaved G-buffer).
    const shared::InterleaveLayout il = interleave_layout(options, g.output_width(), g.output_height());
    const bool tiled = il.n > 1;
    const uint32_t fb_w = shared::interleave_image_width(il), fb_h = shared::interleave_image_height(il);
    const graph::ImageSize fb_size = tiled ? graph::ImageSize::absolute(fb_w, fb_h) : graph::ImageSize::rel(1.0f);
    const VkFormat f32x4 = VK_FORMAT_R32G32B32A32_SFLOAT;
    const Data& d = g.add_pass<Data>(
        prefixed_pass(options, "shadow-trace"),
        [&](graph::Builder& b, Data& d) {
            d.position = b.read(gb.position, Access::storage_read_compute);
            d.normal = b.read(gb.normal, Access::storage_read_compute);
            d.albedo = b.read(gb.albedo, Access::storage_read_compute);
            for (size_t t = 0; t < n; ++t) d.sums[t] = b.read(splat.sums[t], Access::storage_read_compute);
            d.s = b.write(b.create_image(prefixed_resource(options, tiled ? "interleave.tiles.s" : "shadow.s"), {f32x4, fb_size}),
                          Access::storage_write_compute);
            d.u = b.write(b.create_image(prefixed_resource(options, tiled ? "interleave.tiles.u" : "shadow.u"), {f32x4, fb_size}),
                          Access::storage_write_compute);
            d.frame = b.read(sh.frame, Access::storage_read_compute);
            d.header = b.read(lgh.header, Access::storage_read_compute);
            d.lights = b.read(lgh.lights, Access::storage_read_compute);
            d.slots = b.read(splat.slots, Access::storage_read_compute);
            d.bvh = b.read(sh.bvh, Access::storage_read_compute);
            d.counters = b.write(counters, Access::storage_read_write_compute);
        },
        [p, options, n, fb_w, fb_h](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            auto sum = [&](size_t t) { return pc.view(d.sums[t < n ? t : 0]); };
            cmd.bindings(vk::Bindings()
                             .buffer(0, pc.buffer(d.frame))
                             .buffer(1, pc.buffer(d.header))
                             .buffer(2, pc.buffer(d.lights))
                             .buffer(3, pc.buffer(d.slots))
                             .storage_image(4, pc.view(d.position))
                             .storage_image(5, pc.view(d.normal))
                             .storage_image(6, pc.view(d.albedo))
                             .storage_image(7, sum(0))
                             .storage_image(12, sum(1))
                             .storage_image(13, sum(2))
                             .storage_image(14, sum(3))
                             .storage_image(8, pc.view(d.s))
                             .storage_image(10, pc.view(d.u))
                             .buffer(9, pc.buffer(d.bvh))
                             .buffer(11, pc.buffer(d.counters)));
            const VkExtent2D ext = pc.output_size();
            cmd.push(splat_push(options, ext.width, ext.height));
            cmd.dispatch_threads(fb_w, fb_h);
        });
    counters = d.counters;
    return ShadowImages{d.s, d.u};
}

rt::Result<ImageHandle> add_shadow_denoise(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, ImageHandle splat,
                                           const ShadowImages& su, uint32_t steps, const std::string& prefix) {
    SplatOptions names;
    names.prefix = prefix;
    GL_TRY_ASSIGN(const vk::Pipeline* p, env.pipelines.compute("shadow/denoise.comp"));
    struct Data {
        ImageHandle s, u, normal, motion, splat, out;
        ImageHandle ping_s, ping_u, pong_s, pong_u;
    };
    const VkFormat f32x4 = VK_FORMAT_R32G32B32A32_SFLOAT;
    const Data& d = g.add_pass<Data>(
        prefixed_pass(names, "shadow-denoise"),
        [&](graph::Builder& b, Data& d) {
            d.s = b.read(su.s, Access::storage_read_compute);
            d.u = b.read(su.u, Access::storage_read_compute);
            d.normal = b.read(gb.normal, Access::storage_read_compute);
            d.motion = b.read(gb.motion, Access::storage_read_compute);
            d.splat = b.read(splat, Access::storage_read_compute);
            d.out = b.write(b.create_image(prefixed_resource(names, "indirect"), {f32x4}), Access::storage_write_compute);
            d.ping_s = b.write(b.create_image(prefixed_resource(names, "shadow.denoise.s0"), {f32x4}), Access::storage_read_write_compute);
            d.ping_u = b.write(b.create_image(prefixed_resource(names, "shadow.denoise.u0"), {f32x4}), Access::storage_read_write_compute);
            d.pong_s = b.write(b.create_image(prefixed_resource(names, "shadow.denoise.s1"), {f32x4}), Access::storage_read_write_compute);
            d.pong_u = b.write(b.create_image(prefixed_resource(names, "shadow.denoise.u1"), {f32x4}), Access::storage_read_write_compute);
        },
        [p, steps](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            const VkExtent2D ext = pc.output_size();
            // Step i reads the previous step's output (the raw S, U first) and writes ping or pong; the last step
            // (or a single ratio-only step when steps = 0) also writes the indirect light.
            const uint32_t passes = std::max<uint32_t>(steps, 1);
            for (uint32_t i = 0; i < passes; ++i) {
                if (i > 0)
                    cmd.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
                const bool even = i % 2 == 0;
                const ImageHandle in_s = i == 0 ? d.s : (even ? d.pong_s : d.ping_s);
                const ImageHandle in_u = i == 0 ? d.u : (even ? d.pong_u : d.ping_u);
                cmd.bindings(vk::Bindings()
                                 .storage_image(0, pc.view(in_s))
                                 .storage_image(1, pc.view(in_u))
                                 .storage_image(2, pc.view(even ? d.ping_s : d.pong_s))
                                 .storage_image(3, pc.view(even ? d.ping_u : d.pong_u))
                                 .storage_image(4, pc.view(d.normal))
                                 .storage_image(5, pc.view(d.motion))
                                 .storage_image(6, pc.view(d.splat))
                                 .storage_image(7, pc.view(d.out)));
                struct Push { int32_t step; uint32_t last, width, height; } push{
                    steps == 0 ? 0 : int32_t(1u << i), i + 1 == passes ? 1u : 0u, ext.width, ext.height};
                cmd.push(push);
                cmd.dispatch_threads(ext.width, ext.height);
            }
        });
    return d.out;
}

}  // namespace render::passes
