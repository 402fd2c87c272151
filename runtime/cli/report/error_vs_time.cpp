#include "runtime/cli/report/error_vs_time.h"
#include "runtime/cli/frame_figures.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "render/cpu/bias_compensation.h"
#include "render/cpu/cpu_renderer.h"
#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "runtime/log.h"
#include "runtime/metrics/flip.h"
#include "runtime/metrics/image_diff.h"
#include "runtime/scene/scene_file.h"

namespace cli::report {
namespace {

struct Row {
    SweepConfig config;
    double time_ms = 0;          // median over the timing frames
    double vpls = 0;
    double relmse = 0, rmse = 0, flip = 0;   // final image vs the path-traced reference
    double lgh_relmse = -1;      // indirect vs IR with visibility on the same VPLs (LGH only; -1 = not measured)
    int lgh_stride = 0;          // pixel stride of that comparison
};

// The passes that make the indirect light.
bool indirect_pass(const std::string& name) {
    for (const char* prefix : {"vpl-", "lgh-", "shadow-", "interleave-", "temporal"})
        if (name.rfind(prefix, 0) == 0) return true;
    return name == "ir";
}

std::vector<shared::Vpl> vpls_of(const render::FrameOutputs& o) {
    const render::StageBuffer& b = o.buffers.at("vpls");
    std::vector<shared::Vpl> v(b.count);
    if (!v.empty()) std::memcpy(v.data(), b.bytes.data(), v.size() * sizeof(shared::Vpl));
    return v;
}

// Best (lowest) relmse among rows of `method` with time <= budget; < 0 when none fits.
double best_within(const std::vector<Row>& rows, const std::string& method, double budget) {
    double best = -1;
    for (const Row& r : rows)
        if (r.config.method == method && r.time_ms <= budget && (best < 0 || r.relmse < best)) best = r.relmse;
    return best;
}

}  // namespace

rt::Status run_error_vs_time(const ErrorVsTimeOptions& opt) {
    const auto t_start = std::chrono::steady_clock::now();
    std::error_code ec;
    std::filesystem::create_directories(opt.out_dir, ec);
    if (ec) return rt::Error{rt::str(opt.out_dir, ": cannot create the output folder: ", ec.message())};
    GL_TRY_ASSIGN(rt::Scene scene, rt::load_scene(opt.scene));
    render::vk::ContextOptions co;
    co.validation = opt.validation;
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create(co));
    GL_TRY_ASSIGN(auto gpu, render::GpuRenderer::create(*ctx));
    render::cpu::CpuRenderer cpu;
    render::Extractor extractor;
    uint64_t frame_index = 0;
    rt::Settings base = opt.base;
    // The direct term is the same for every configuration; enough area-light samples keep its noise out of the
    // comparison.
    if (!base.explicit_values().count("direct.area_samples")) GL_TRY(base.set("direct.area_samples", "256", "report"));
    // Each configuration's frames are independent estimates (new seeds): no temporal history carried between them.
    if (!base.explicit_values().count("temporal")) GL_TRY(base.set("temporal", "off", "report"));
    auto snapshot = [&](const rt::Settings& s) -> rt::Result<render::FrameSnapshot> {
        render::ExtractRequest req;
        req.width = opt.width;
        req.height = opt.height;
        req.overrides = s;
        req.frame = frame_index++;
        return extractor.extract(scene, req);
    };

    // The path-traced reference.
    rt::Settings pts = base;
    GL_TRY(pts.set("gi", "pathtrace", "report"));
    GL_TRY(pts.set("spp", std::to_string(opt.reference_spp), "report"));
    GL_TRY(pts.set("seed", "0", "report"));
    GL_TRY_ASSIGN(render::FrameSnapshot pt_snap, snapshot(pts));
    render::FrameRequest pt_req;
    pt_req.progress = true;
    pt_req.reference_cache = opt.cache_dir;
    const auto t_pt = std::chrono::steady_clock::now();
    GL_TRY_ASSIGN(render::FrameOutputs pt_out, cpu.render(pt_snap, pt_req, {}));
    const double pt_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_pt).count();
    const rt::Image& reference = pt_out.final;
    GL_TRY(rt::write_exr(reference, (std::filesystem::path(opt.out_dir) / "reference_pathtrace.exr").string()));

    // Brute-force IR with visibility on the LGH's own VPLs, per VPL setting (the same seed gives the same VPLs).
    std::map<std::string, std::pair<rt::Image, int>> ir_same_vpls;   // vpl.count -> (subset image, stride)

    std::vector<Row> rows;
    for (size_t ci = 0; ci < opt.sweep.size(); ++ci) {
        const SweepConfig& c = opt.sweep[ci];
        std::fprintf(stderr, "report: [%zu/%zu] %s\n", ci + 1, opt.sweep.size(), c.name.c_str());
        Row row;
        row.config = c;
        std::vector<double> times;
        // A temporal sequence: its own renderer (no history from another configuration), the same VPLs in every
        // frame, the filter on; the last frame is measured. Otherwise independent frames, the first measured.
        const bool sequence = c.frames > 1;
        std::unique_ptr<render::GpuRenderer> own;
        if (sequence) {
            GL_TRY_ASSIGN(own, render::GpuRenderer::create(*ctx));
        }
        render::GpuRenderer& renderer = sequence ? *own : *gpu;
        const int frames = sequence ? c.frames : std::max(1, opt.timing_frames);
        const int measured = sequence ? frames - 1 : 0;
        for (int f = 0; f < frames; ++f) {
            rt::Settings s = base;
            GL_TRY(s.set("gi", c.method, "report"));
            if (c.method == "ir") GL_TRY(s.set("lgh.shadows", "on", "report"));
            if (sequence) GL_TRY(s.set("temporal", "on", "report"));
            for (const auto& [k, v] : c.settings) GL_TRY(s.set(k, v, rt::str("sweep config '", c.name, "'")));
            GL_TRY(s.set("seed", std::to_string(sequence ? 0 : f), "report"));   // new VPLs every independent frame
            GL_TRY_ASSIGN(render::FrameSnapshot snap, snapshot(s));
            render::FrameRequest req;
            if (f == measured) req.exports = {"indirect", "vpls", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo"};
            GL_TRY_ASSIGN(render::FrameOutputs o, renderer.render(snap, req));
            double ms = 0;
            for (const auto& p : o.passes)
                if (indirect_pass(p.name)) ms += p.gpu_ms;
            times.push_back(ms);
            if (f != measured) continue;
            row.vpls = o.counters["vpl.count"];
            GL_TRY_ASSIGN(const rt::metrics::DiffStats d, rt::metrics::compare_images(o.final, reference));
            GL_TRY_ASSIGN(const rt::metrics::FlipResult fl, rt::metrics::flip_hdr(o.final, reference));
            row.relmse = d.relmse;
            row.rmse = d.rmse;
            row.flip = fl.stats.mean;
            if (c.method != "lgh") continue;
            // The LGH against brute force with visibility on the same VPLs (pixel subset).
            const std::string key = s.explicit_values().count("vpl.count") ? s.explicit_values().at("vpl.count") : "";
            const std::vector<shared::Vpl> vpls = vpls_of(o);
            const double rays = double(opt.width) * opt.height * std::max<size_t>(vpls.size(), 1);
            const int stride = std::max(1, int(std::ceil(std::sqrt(rays / opt.ir_rays_budget))));
            if (!ir_same_vpls.count(key)) {
                render::cpu::GBufferImages g;
                g.position = cli::every_nth_pixel(o.images.at("gbuffer.position"), stride);
                g.normal = cli::every_nth_pixel(o.images.at("gbuffer.normal"), stride);
                g.albedo = cli::every_nth_pixel(o.images.at("gbuffer.albedo"), stride);
                render::FrameSnapshot sub = snap;
                sub.width = g.position.width;
                sub.height = g.position.height;
                if (!cpu.rays()) {
                    GL_TRY_ASSIGN(render::FrameSnapshot small, snapshot(base));
                    GL_TRY_ASSIGN(const render::FrameOutputs unused, cpu.render(small, {}, {}));
                    (void)unused;
                }
                std::fprintf(stderr, "report:   brute force with visibility on the same %zu VPLs, every %d-th pixel\n",
                             vpls.size(), stride);
                ir_same_vpls[key] = {render::cpu::cpu_ir(sub, g, vpls, cpu.rays(), true), stride};
            }
            const auto& [ir_img, ir_stride] = ir_same_vpls[key];
            GL_TRY_ASSIGN(const double e, rt::metrics::relmse(cli::every_nth_pixel(o.images.at("indirect"), ir_stride), ir_img));
            row.lgh_relmse = e;
            row.lgh_stride = ir_stride;
        }
        std::vector<double> sorted = times;
        std::sort(sorted.begin(), sorted.end());
        row.time_ms = sorted[sorted.size() / 2];
        rows.push_back(row);
    }

    // The clamping bias: brute force with visibility on about 3K VPLs as the G-term bound varies, against the
    // path tracer (no bound), and the same frames with the bias compensation (render/cpu/bias_compensation.h,
    // CPU gather rays on the GPU frame's G-buffer and VPLs) added. "Corners": the pixels where the bound removes
    // at least 2 % of the hemisphere's G-term (the compensation's own measure).
    nlohmann::ordered_json clamp = nlohmann::ordered_json::array();
    for (const char* eps : {"0.001", "0.003", "0.01", "0.03", "0.1"}) {
        rt::Settings s = base;
        GL_TRY(s.set("gi", "ir", "report"));
        GL_TRY(s.set("lgh.shadows", "on", "report"));
        GL_TRY(s.set("vpl.count", "4839", "report"));
        GL_TRY(s.set("lgh.epsilon", eps, "report"));
        GL_TRY(s.set("seed", "0", "report"));
        GL_TRY_ASSIGN(render::FrameSnapshot snap, snapshot(s));
        render::FrameRequest req;
        req.exports = {"vpls", "gbuffer.position", "gbuffer.normal", "gbuffer.albedo"};
        GL_TRY_ASSIGN(render::FrameOutputs o, gpu->render(snap, req));
        render::cpu::GBufferImages g;
        g.position = std::move(o.images.at("gbuffer.position"));
        g.normal = std::move(o.images.at("gbuffer.normal"));
        g.albedo = std::move(o.images.at("gbuffer.albedo"));
        render::cpu::CompensationOptions co = render::cpu::compensation_options(snap);
        co.spp = opt.compensation_spp;
        const auto t_comp = std::chrono::steady_clock::now();
        GL_TRY_ASSIGN(const render::cpu::Compensation comp,
                      render::cpu::cpu_bias_compensation(snap, g, vpls_of(o), *cpu.rays(), co));
        const double comp_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_comp).count();
        rt::Image compensated = o.final;
        for (size_t i = 0; i < compensated.rgba.size(); i += 4)
            for (int k = 0; k < 3; ++k) compensated.rgba[i + k] += comp.radiance.rgba[i + k];
        GL_TRY_ASSIGN(const rt::metrics::DiffStats d, rt::metrics::compare_images(o.final, reference));
        GL_TRY_ASSIGN(const rt::metrics::DiffStats dc, rt::metrics::compare_images(compensated, reference));
        double sum_ir = 0, sum_pt = 0, sum_c = 0, corner_ir = 0, corner_pt = 0, corner_c = 0;
        size_t corners = 0;
        for (size_t i = 0; i < reference.rgba.size(); i += 4) {
            const bool corner = comp.removed.rgba[i] >= 0.02f;
            corners += corner ? 1 : 0;
            for (int k = 0; k < 3; ++k) {
                sum_ir += o.final.rgba[i + k];
                sum_pt += reference.rgba[i + k];
                sum_c += compensated.rgba[i + k];
                if (!corner) continue;
                corner_ir += o.final.rgba[i + k];
                corner_pt += reference.rgba[i + k];
                corner_c += compensated.rgba[i + k];
            }
        }
        auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
        clamp.push_back({{"epsilon", std::stod(eps)}, {"relmse_vs_pathtrace", d.relmse},
                         {"energy_ratio_vs_pathtrace", ratio(sum_ir, sum_pt)},
                         {"compensated_relmse_vs_pathtrace", dc.relmse},
                         {"compensated_energy_ratio_vs_pathtrace", ratio(sum_c, sum_pt)},
                         {"corner_pixels", corners}, {"corner_energy_ratio_vs_pathtrace", ratio(corner_ir, corner_pt)},
                         {"compensated_corner_energy_ratio_vs_pathtrace", ratio(corner_c, corner_pt)},
                         {"compensation_seconds", comp_s}, {"compensation_spp", co.spp},
                         {"compensation_gathers", double(comp.gathers)}});
    }

    // The budget check: for budgets from 1 % to 100 % of brute-force IR with 10K VPLs, the best LGH and the best IR.
    double t_ir10k = -1;
    for (const Row& r : rows)
        if (r.config.method == "ir" && r.config.settings.count("vpl.count") && r.config.settings.at("vpl.count") == "16130")
            t_ir10k = r.time_ms;
    nlohmann::ordered_json budgets = nlohmann::ordered_json::array();
    for (double fraction : {0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1.0}) {
        if (t_ir10k < 0) break;
        const double b = fraction * t_ir10k;
        const double l = best_within(rows, "lgh", b), i = best_within(rows, "ir", b);
        std::string verdict;
        if (l < 0) verdict = "fails: no LGH configuration fits";
        else if (i < 0) verdict = "passes: no IR configuration fits this budget";
        else if (l < i && (fraction > 0.01 || i >= 10.0 * l)) verdict = rt::str("passes: LGH ", i / l, "x lower");
        else verdict = rt::str("fails: LGH/IR relmse ", l / i, fraction <= 0.01 ? " (needs 10x lower at 1 %)" : "");
        budgets.push_back({{"fraction", fraction}, {"budget_ms", b}, {"best_lgh_relmse", l}, {"best_ir_relmse", i},
                           {"verdict", verdict}});
    }

    // Files.
    const std::filesystem::path dir(opt.out_dir);
    {
        std::ofstream csv(dir / "results.csv");
        csv << "name,method,vpls,time_ms,relmse_vs_pathtrace,rmse_vs_pathtrace,hdr_flip_vs_pathtrace,"
               "relmse_vs_ir_same_vpls,ir_pixel_stride,settings\n";
        for (const Row& r : rows) {
            std::string set;
            for (const auto& [k, v] : r.config.settings) set += (set.empty() ? "" : " ") + k + "=" + v;
            if (r.config.frames > 1) set += rt::str(" frames=", r.config.frames);
            csv << '"' << r.config.name << "\"," << r.config.method << ',' << r.vpls << ',' << r.time_ms << ','
                << r.relmse << ',' << r.rmse << ',' << r.flip << ',' << r.lgh_relmse << ',' << r.lgh_stride << ",\""
                << set << "\"\n";
        }
    }
    const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    nlohmann::ordered_json j;
    j["scene"] = opt.scene;
    j["size"] = {opt.width, opt.height};
    j["device"] = ctx->info().describe();
    j["time_source"] = "GPU frame graph per-pass times of the indirect-light passes (lavapipe: host clock around "
                       "one submission per pass); median of the timing frames, each with new VPLs (a temporal "
                       "sequence: median over its frames, same VPLs, error of its last frame)";
    j["reference"] = {{"method", "CPU path tracer (Embree), no G-term bound"}, {"spp", opt.reference_spp},
                      {"seconds", pt_seconds}};
    j["configs"] = nlohmann::ordered_json::array();
    for (const Row& r : rows)
        j["configs"].push_back({{"name", r.config.name}, {"method", r.config.method}, {"settings", r.config.settings},
                                {"frames", r.config.frames}, {"vpls", r.vpls}, {"time_ms", r.time_ms},
                                {"relmse", r.relmse}, {"rmse", r.rmse}, {"hdr_flip", r.flip}, {"relmse_vs_ir_same_vpls", r.lgh_relmse},
                                {"ir_pixel_stride", r.lgh_stride}});
    j["budgets"] = budgets;
    j["clamping_bias"] = clamp;
    j["total_seconds"] = total_s;
    {
        std::ofstream out(dir / "results.json");
        out << j.dump(2) << "\n";
    }
    {
        std::ofstream md(dir / "summary.md");
        md << "# Error against run time: " << opt.scene << ", " << opt.width << "x" << opt.height << "\n\n"
           << "Device: " << ctx->info().describe() << ". Times: " << j["time_source"].get<std::string>() << ". "
           << "Total error against the CPU path tracer (" << opt.reference_spp << " spp); the LGH's own error "
           << "against brute-force VPLs with visibility on the same VPLs. The report took " << int(total_s) << " s.\n\n"
           << "| configuration | VPLs | time (ms) | relmse vs path tracer | HDR-FLIP | relmse vs IR, same VPLs |\n"
           << "|---|---|---|---|---|---|\n";
        for (const Row& r : rows) {
            char line[512];
            std::snprintf(line, sizeof line, "| %s | %.0f | %.1f | %.4f | %.4f | %s |\n", r.config.name.c_str(),
                          r.vpls, r.time_ms, r.relmse, r.flip,
                          r.lgh_relmse < 0 ? "" : rt::str(r.lgh_relmse, r.lgh_stride > 1 ? rt::str(" (every ", r.lgh_stride, "th px)") : "").c_str());
            md << line;
        }
        md << "\n## Time budgets (fractions of brute-force IR with 10K VPLs)\n\n| budget | ms | best LGH | best IR | verdict |\n|---|---|---|---|---|\n";
        for (const auto& b : budgets) {
            char line[512];
            std::snprintf(line, sizeof line, "| %.0f %% | %.1f | %.4f | %.4f | %s |\n", 100 * b["fraction"].get<double>(),
                          b["budget_ms"].get<double>(), b["best_lgh_relmse"].get<double>(),
                          b["best_ir_relmse"].get<double>(), b["verdict"].get<std::string>().c_str());
            md << line;
        }
        md << "\n(-1: no configuration of that method fits the budget.)\n\n## Clamping bias and its compensation (IR, "
              "about 3K VPLs, vs the path tracer)\n\n"
              "Bounded: the G-term bound d² -> d² + ε². Compensated: plus the light the bound removes, gathered by CPU "
              "path tracing from each pixel (`--set ir.bias_compensation=on`, render/cpu/bias_compensation.h; its "
              "wall time on this machine). Corners: the pixels where the bound removes at least 2 % of the G-term. "
              "Energy ratios stay below 1 by the VPLs' bounce cap even without a bound.\n\n"
              "| ε / scene radius | relmse | compensated | energy | compensated | corner px | corner energy | "
              "compensated | compensation s |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const auto& c : clamp) {
            char line[384];
            std::snprintf(line, sizeof line, "| %g | %.4f | %.4f | %.4f | %.4f | %d | %.4f | %.4f | %.2f |\n",
                          c["epsilon"].get<double>(), c["relmse_vs_pathtrace"].get<double>(),
                          c["compensated_relmse_vs_pathtrace"].get<double>(),
                          c["energy_ratio_vs_pathtrace"].get<double>(),
                          c["compensated_energy_ratio_vs_pathtrace"].get<double>(), c["corner_pixels"].get<int>(),
                          c["corner_energy_ratio_vs_pathtrace"].get<double>(),
                          c["compensated_corner_energy_ratio_vs_pathtrace"].get<double>(),
                          c["compensation_seconds"].get<double>());
            md << line;
        }
    }
    if (!opt.plot_script.empty()) {
        const std::string python = std::filesystem::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
        const std::string cmd = rt::str(python, " '", opt.plot_script, "' '", (dir / "results.json").string(), "' '",
                                        (dir / "error_vs_time.png").string(), "'");
        if (std::system(cmd.c_str()) != 0)
            return rt::Error{rt::str("report: the plot script failed (", cmd, "); results.csv, results.json and "
                                     "summary.md are written; python3-matplotlib is installed by scripts/setup.sh")};
    }
    std::fprintf(stderr, "report: wrote %s/{results.csv,results.json,summary.md%s} in %.0f s\n", opt.out_dir.c_str(),
                 opt.plot_script.empty() ? "" : ",error_vs_time.png", total_s);
    if (const int n = ctx->validation_errors() + ctx->validation_warnings(); n > 0)
        return rt::Error{rt::str("report: the validation layer reported ", n, " message(s)")};
    return {};
}

}  // namespace cli::report
