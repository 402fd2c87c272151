#include "tests/support/render_test.h"

#include <gtest/gtest.h>

#include "runtime/metrics/image_diff.h"

namespace test {

render::cpu::GBufferImages gbuffer_of(const render::FrameOutputs& o, const std::string& prefix) {
    render::cpu::GBufferImages gb;
    gb.position = o.images.at(prefix + "position");
    gb.normal = o.images.at(prefix + "normal");
    gb.albedo = o.images.at(prefix + "albedo");
    gb.motion = o.images.at(prefix + "motion");
    return gb;
}

rt::Result<render::FrameOutputs> cpu_render_from_gpu(const render::FrameSnapshot& snap, const render::FrameOutputs& gpu,
                                                     std::vector<std::string> exports) {
    render::cpu::GBufferImages gb = gbuffer_of(gpu);
    gb.ids = gpu.images.at("gbuffer.ids");
    gb.emission = gpu.images.at("gbuffer.emission");
    const auto vpls = buffer_of<shared::Vpl>(gpu, "vpls");
    const auto header = buffer_of<shared::LghHeader>(gpu, "lgh.header").at(0);
    const auto lights = buffer_of<shared::GridLight>(gpu, "lgh.lights");
    render::cpu::StageInputs in;
    in.gbuffer = &gb;
    in.vpls = &vpls;
    in.lgh_header = &header;
    in.lgh_lights = &lights;
    render::cpu::CpuRenderer cpu;
    render::FrameRequest req;
    req.exports = std::move(exports);
    return cpu.render(snap, req, in);
}

GpuFrame render_gpu_frame(render::vk::Context& ctx, const rt::Scene& scene, int width, int height,
                          const rt::Settings& settings, std::vector<std::string> exports) {
    RenderSetup setup;
    setup.width = width;
    setup.height = height;
    setup.settings = settings;
    auto snap = snapshot_of(scene, setup);
    if (!snap) {
        ADD_FAILURE() << snap.error().message;
        return {};
    }
    auto gpu = render::GpuRenderer::create(ctx);
    if (!gpu) {
        ADD_FAILURE() << gpu.error().message;
        return {};
    }
    render::FrameRequest req;
    req.exports = std::move(exports);
    auto out = (*gpu)->render(*snap, req);
    if (!out) {
        ADD_FAILURE() << out.error().message;
        return {std::move(*snap), {}};
    }
    return {std::move(*snap), std::move(*out)};
}

rt::Result<render::FrameSnapshot> snapshot_of(const rt::Scene& scene, const RenderSetup& setup) {
    render::Extractor ex;
    render::ExtractRequest req;
    req.width = setup.width;
    req.height = setup.height;
    req.frame = setup.frame;
    req.overrides = setup.settings;
    return ex.extract(scene, req);
}

std::vector<uint8_t> interior_mask(const rt::Image& a, const rt::Image& b) {
    const int w = a.width, h = a.height;
    std::vector<uint8_t> mask(size_t(w) * h, 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const float id = a.pixel(x, y)[0];
            bool same = true;
            for (int dy = -1; dy <= 1 && same; ++dy)
                for (int dx = -1; dx <= 1 && same; ++dx) {
                    const int xx = std::clamp(x + dx, 0, w - 1), yy = std::clamp(y + dy, 0, h - 1);
                    same = a.pixel(xx, yy)[0] == id && b.pixel(xx, yy)[0] == id;
                }
            mask[size_t(y) * w + x] = same ? 1 : 0;
        }
    return mask;
}

size_t geometry_pixels(const rt::Image& ids) {
    size_t n = 0;
    for (size_t i = 0; i < ids.pixel_count(); ++i) n += ids.rgba[i * 4] > 0.0f;
    return n;
}

double masked_relmse(const rt::Image& test, const rt::Image& ref, const std::vector<uint8_t>& mask) {
    rt::metrics::DiffOptions opt;
    opt.mask = mask;
    auto r = rt::metrics::compare_images(test, ref, opt);
    return r ? r->relmse : 1e30;
}

}  // namespace test
