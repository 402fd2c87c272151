// `gridlight bench interleave` (issue L5): on cornell at about 100K VPLs, for n = 1, 2, 4 and 256x256, 640x360:
//   - the splat pass (lgh-splat with the shadow-sample selection) and the interleave passes around it,
//   - the whole frame with the VPLs and the LGH imported (every pass of a frame after the first), and the share of
//     the shadow rays (shadow-trace) in it,
//   - relmse of the shadowed LGH indirect light against CPU brute-force IR with visibility on the same VPLs (the GPU's
//     exported VPLs and G-buffer): IR is evaluated on a strided subset of the frame's pixels (every s-th pixel in x
//     and y of the very same G-buffer, about 1000 pixels; all of them would take hours of shadow rays), and the
//     LGH is compared on those same pixels.
// Pass times from the frame graph (lavapipe: host clock around one submission per pass); medians of --reps frames
// after a warm-up frame.
#include <cmath>
#include <cstring>

#include "render/cpu/cpu_renderer.h"
#include "render/cpu/ray_scene.h"
#include "render/gpu_renderer.h"
#include "render/scene_geometry.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/cli/frame_figures.h"
#include "runtime/metrics/image_diff.h"
#include "runtime/scene/builtin_scenes.h"

namespace {

struct SizeResult {
    double splat_ms[3] = {}, frame_ms[3] = {}, trace_ms[3] = {}, relmse[3] = {};
};

rt::Result<SizeResult> run_size(render::GpuRenderer& renderer, render::Extractor& extractor, const rt::Scene& scene, const cli::BenchArgs& args,
                                cli::BenchReport& report, int w, int h, double vpls_target) {
    SizeResult res;
    const int reps = std::max(1, args.repetitions);
    const int ns[3] = {1, 2, 4};
    std::vector<shared::Vpl> vpls;
    render::cpu::GBufferImages gb;
    render::FrameSnapshot snap0;
    std::vector<rt::Image> indirect(3);
    for (int k = 0; k < 3; ++k) {
        rt::Settings s = args.settings;
        GL_TRY(s.set("gi", "lgh"));
        GL_TRY(s.set("lgh.alpha", "2"));
        GL_TRY(s.set("lgh.shadows", "on"));
        GL_TRY(s.set("shadow.samples", "4"));
        GL_TRY(s.set("vpl.count", cli::cornell_vpl_slots(vpls_target)));
        GL_TRY(s.set("interleave", std::to_string(ns[k])));
        std::vector<double> splat, whole, trace, merge, filter, deint;
        for (int r = 0; r <= reps; ++r) {
            render::ExtractRequest req;
            req.width = w;
            req.height = h;
            req.overrides = s;
            req.frame = 0;   // the same frame: the same seeds, VPLs and LGH (imported after the first)
            GL_TRY_ASSIGN(render::FrameSnapshot snap, extractor.extract(scene, req));
            render::FrameRequest fr;
            if (r == 0) {
                fr.exports = {"indirect"};
                if (k == 0)
                    fr.exports.insert(fr.exports.end(), {"vpls", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo",
                                                         "gbuffer.motion", "gbuffer.ids", "gbuffer.emission"});
            }
            GL_TRY_ASSIGN(render::FrameOutputs o, renderer.render(snap, fr));
            if (r == 0) {
                indirect[k] = o.images.at("indirect");
                if (k == 0) {
                    snap0 = snap;
                    const render::StageBuffer& b = o.buffers.at("vpls");
                    vpls.resize(b.count);
                    if (!vpls.empty()) std::memcpy(vpls.data(), b.bytes.data(), vpls.size() * sizeof(shared::Vpl));
                    gb.position = o.images.at("gbuffer.position");
                    gb.normal = o.images.at("gbuffer.normal");
                    gb.albedo = o.images.at("gbuffer.albedo");
                    gb.motion = o.images.at("gbuffer.motion");
                    gb.ids = o.images.at("gbuffer.ids");
                    gb.emission = o.images.at("gbuffer.emission");
                }
                continue;
            }
            splat.push_back(cli::pass_ms(o, "lgh-splat"));
            whole.push_back(cli::frame_ms(o));
            trace.push_back(cli::pass_ms(o, "shadow-trace"));
            merge.push_back(cli::pass_ms(o, "interleave-merge"));
            filter.push_back(cli::pass_ms(o, "interleave-filter"));
            deint.push_back(cli::pass_ms(o, "interleave-gbuffer"));
        }
        res.splat_ms[k] = cli::median(splat);
        res.frame_ms[k] = cli::median(whole);
        res.trace_ms[k] = cli::median(trace);
        report.rows.push_back(cli::BenchRow{{"n", double(ns[k])},
                                            {"width", double(w)},
                                            {"height", double(h)},
                                            {"vpls", double(vpls.size())},
                                            {"splat_select_ms", res.splat_ms[k]},
                                            {"deinterleave_ms", cli::median(deint)},
                                            {"merge_ms", cli::median(merge)},
                                            {"filter_ms", cli::median(filter)},
                                            {"shadow_trace_ms", res.trace_ms[k]},
                                            {"frame_ms", res.frame_ms[k]},
                                            {"shadow_trace_share", res.trace_ms[k] / res.frame_ms[k]}});
    }
    // Brute force with visibility on the same VPLs at every stride-th pixel of the same G-buffer.
    const int stride = std::max(1, int(std::lround(std::sqrt(double(w) * h / 1000.0))));
    render::cpu::GBufferImages sub;
    sub.position = cli::every_nth_pixel(gb.position, stride);
    sub.normal = cli::every_nth_pixel(gb.normal, stride);
    sub.albedo = cli::every_nth_pixel(gb.albedo, stride);
    sub.motion = cli::every_nth_pixel(gb.motion, stride);
    sub.ids = cli::every_nth_pixel(gb.ids, stride);
    sub.emission = cli::every_nth_pixel(gb.emission, stride);
    render::FrameSnapshot ss = snap0;
    ss.width = sub.position.width;
    ss.height = sub.position.height;
    render::SceneGeometry geometry;
    GL_TRY(geometry.update(ss));
    GL_TRY_ASSIGN(auto rays, render::cpu::RayScene::create(geometry.scene()));
    const rt::Image ir = render::cpu::cpu_ir(ss, sub, vpls, rays.get(), true);
    for (int k = 0; k < 3; ++k) {
        GL_TRY_ASSIGN(res.relmse[k], rt::metrics::relmse(cli::every_nth_pixel(indirect[k], stride), ir));
    }
    report.rows.push_back(cli::BenchRow{{"compare", std::string("relmse vs CPU IR with visibility (same VPLs)")},
                                        {"width", double(w)},
                                        {"height", double(h)},
                                        {"ir_pixels", double(ss.width) * ss.height},
                                        {"ir_stride", double(stride)},
                                        {"relmse_n1", res.relmse[0]},
                                        {"relmse_n2", res.relmse[1]},
                                        {"relmse_n4", res.relmse[2]}});
    return res;
}

rt::Status bench_interleave(const cli::BenchArgs& args, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create({}));
    report.device = ctx->info().describe();
    GL_TRY_ASSIGN(rt::Scene scene, rt::make_builtin_scene("cornell"));
    // One renderer: the VPLs and the LGH are built by the first frame and imported by every later one.
    GL_TRY_ASSIGN(auto renderer, render::GpuRenderer::create(*ctx));
    render::Extractor extractor;
    const double target = args.quick ? 1e4 : 1e5;
    std::vector<std::pair<int, int>> sizes = {{256, 256}, {640, 360}};
    if (args.quick) sizes = {{64, 36}};
    if (args.width > 0 && args.height > 0) sizes = {{args.width, args.height}};
    for (size_t i = 0; i < sizes.size(); ++i) {
        const auto [w, h] = sizes[i];
        GL_TRY_ASSIGN(const SizeResult r, run_size(*renderer, extractor, scene, args, report, w, h, target));
        const std::string tag = std::to_string(w) + "x" + std::to_string(h);
        report.figure("splat_speedup_2x2_" + tag, r.splat_ms[0] / r.splat_ms[1]);
        report.figure("splat_speedup_4x4_" + tag, r.splat_ms[0] / r.splat_ms[2]);
        report.figure("frame_speedup_4x4_" + tag, r.frame_ms[0] / r.frame_ms[2]);
        report.figure("error_ratio_4x4_" + tag, r.relmse[2] / r.relmse[0]);
        if (i + 1 == sizes.size()) {   // the acceptance figures: the last (largest) size, 640x360 by default
            report.figure("splat_speedup_4x4", r.splat_ms[0] / r.splat_ms[2]);
            report.figure("error_ratio_4x4", r.relmse[2] / r.relmse[0]);
            report.figure("frame_speedup_4x4", r.frame_ms[0] / r.frame_ms[2]);
            report.figure("shadow_trace_share_n1", r.trace_ms[0] / r.frame_ms[0]);
            report.figure("shadow_trace_share_n4", r.trace_ms[2] / r.frame_ms[2]);
            report.figure("relmse_n1", r.relmse[0]);
            report.figure("relmse_n4", r.relmse[2]);
        }
    }
    report.notes.push_back("cornell, alpha 2, k = 4 shadow samples, about 100K VPLs; pass times from the frame graph "
                           "(lavapipe: host clock around one submission per pass), medians of --reps frames after a "
                           "warm-up frame, VPLs and LGH imported; splat = the lgh-splat pass with the selection; frame "
                           "= every pass of the frame; relmse of 'indirect' against CPU brute-force IR with visibility "
                           "on the GPU's own VPLs, evaluated at every stride-th pixel (x and y) of the GPU's G-buffer");
    return {};
}

GL_REGISTER_BENCH("interleave", "interleaved sampling: splat and frame times for n = 1, 2, 4; error vs IR (issue L5)",
                  bench_interleave);

}  // namespace
