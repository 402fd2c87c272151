#include "render/passes/direct.h"

#include "render/lgh/many_lights.h"
#include "render/vk/cmd.h"
#include "shared/lights.h"

namespace render::passes {

rt::Result<ImageHandle> add_direct(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, BufferHandle& counters) {
    const bool shadows = env.snap.settings.boolean("direct.shadows");
    vk::ComputePipelineDesc desc{"direct/direct.comp"};
    desc.spec.set(0, shadows ? 1u : 0u);
    GL_TRY_ASSIGN(const vk::Pipeline* p, env.pipelines.compute(shadows ? "direct:shadows" : "direct", desc));
    const uint32_t area_samples = static_cast<uint32_t>(env.snap.settings.integer("direct.area_samples"));

    // Split the frame's (light, sample) pairs into chunks of at most k_direct_rays_per_dispatch rays.
    struct Chunk { uint32_t first_light, first_sample, rays; };
    std::vector<Chunk> chunks;
    Chunk cur{0, 0, 0};
    // Many-light members are lit through their own hierarchy (render/passes/many_lights.h): a chunk never spans
    // one, so the shader's consecutive walk over lights skips them.
    const lgh::ManyLights many = lgh::many_light_members(env.snap);
    for (uint32_t li = 0; li < env.snap.lights.size(); ++li) {
        if (many.is_member(li)) {
            if (cur.rays) chunks.push_back(cur);
            cur.rays = 0;
            continue;
        }
        const uint32_t count = shared::light_sample_count(env.snap.lights[li], area_samples);
        for (uint32_t s = 0; s < count; ++s) {
            if (cur.rays == 0) cur = {li, s, 0};
            if (++cur.rays == k_direct_rays_per_dispatch) {
                chunks.push_back(cur);
                cur.rays = 0;
            }
        }
    }
    if (cur.rays) chunks.push_back(cur);

    struct Data {
        ImageHandle position, normal, albedo, out;
        BufferHandle frame, lights, bvh, counters;
    };
    const SceneHandles sh = env.h;
    const Data& d = g.add_pass<Data>(
        "direct",
        [&](graph::Builder& b, Data& d) {
            d.position = b.read(gb.position, Access::storage_read_compute);
            d.normal = b.read(gb.normal, Access::storage_read_compute);
            d.albedo = b.read(gb.albedo, Access::storage_read_compute);
            d.out = b.write(b.create_image("direct", {VK_FORMAT_R32G32B32A32_SFLOAT}), Access::storage_read_write_compute);
            d.frame = b.read(sh.frame, Access::storage_read_compute);
            d.lights = b.read(sh.lights, Access::storage_read_compute);
            d.bvh = b.read(sh.bvh, Access::storage_read_compute);
            d.counters = b.write(counters, Access::storage_read_write_compute);
        },
        [p, chunks, area_samples](graph::PassContext& pc, const Data& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            cmd.bindings(vk::Bindings()
                             .buffer(0, pc.buffer(d.frame))
                             .buffer(1, pc.buffer(d.lights))
                             .storage_image(2, pc.view(d.position))
                             .storage_image(3, pc.view(d.normal))
                             .storage_image(4, pc.view(d.albedo))
                             .storage_image(5, pc.view(d.out))
                             .buffer(6, pc.buffer(d.bvh))
                             .buffer(7, pc.buffer(d.counters)));
            const VkExtent2D ext = pc.output_size();
            struct Push { uint32_t first_light, first_sample, rays, accumulate, area_samples; };
            // No lights: one dispatch writes zeros.
            std::vector<Chunk> list = chunks.empty() ? std::vector<Chunk>{{0, 0, 0}} : chunks;
            for (size_t i = 0; i < list.size(); ++i) {
                if (i > 0)  // each chunk adds to what the previous one stored
                    cmd.memory_barrier(VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
                cmd.push(Push{list[i].first_light, list[i].first_sample, list[i].rays, i > 0 ? 1u : 0u, area_samples});
                cmd.dispatch_threads(ext.width, ext.height);
            }
        });
    counters = d.counters;
    return d.out;
}

}  // namespace render::passes
