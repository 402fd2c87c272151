// `gridlight bench lgh-build`: the GPU LGH build (render/lgh, issue L2) on synthetic surface-like VPLs in a
// room (render/lgh/synthetic.h) at 1K, 10K, 100K and 1M VPLs (--quick: 1K and 10K; `--set vpl.count=N` adds a
// size, e.g. 10000000 for the memory figure).
// Configurations, measured in alternation within each round so that load from other processes on this shared
// machine hits all alike: the gather build (float, the default), the gather build in fixed point
// (lgh.deterministic), the scatter-all baseline (sizes <= 100K: at 1M it takes tens of seconds a build), and
// at 1M a streaming pass (reads every VPL once, writes one float per VPL) through the same frame-graph path.
// Times are the frame graph's per-pass timings (lavapipe: host clock around one submission per pass, because
// its timestamps do not wait for compute); the build time is the sum over the build's passes; medians of --reps
// rounds after one warm-up round. Figures: gather_vs_scatter_100k = scatter-all / gather total at 100K (per-level
// ratios in the rows), build_vs_stream_1m = gather total / streaming pass at 1M, bytes per VPL of the fitted
// storage and scratch, fixed_over_float_{100k,1m} = the deterministic option's cost, device_mib_10m(_fixed) and
// fits_1gib_10m(_fixed) = storage + scratch of 10M VPLs (computed; see the notes in the output).
#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include "render/graph/vulkan_backend.h"
#include "render/lgh/build.h"
#include "render/lgh/runner.h"
#include "render/lgh/storage.h"
#include "render/lgh/synthetic.h"
#include "render/passes/pipeline_cache.h"
#include "render/vk/cmd.h"
#include "render/vk/context.h"
#include "render/vk/pipeline.h"
#include "runtime/cli/bench/bench.h"

namespace {

namespace vk = render::vk;
namespace lgh = render::lgh;

struct Config {
    std::string name;
    lgh::LghParams params;
};

// Runs the streaming pass as one frame-graph pass; returns its time.
rt::Result<double> run_stream(render::passes::PipelineCache& cache, render::graph::VulkanBackend& be,
                              const vk::Buffer& vpls, const vk::Buffer& out, uint32_t n) {
    GL_TRY_ASSIGN(const vk::Pipeline* p, cache.compute("lgh/stream.comp"));
    render::graph::FrameGraph g(1, 1);
    render::graph::ImportedBuffer iv{vpls.handle(), vpls.size()};
    render::graph::ImportedBuffer io{out.handle(), out.size()};
    const auto hv = g.import_buffer("vpls", iv);
    const auto ho = g.import_buffer("stream.out", io);
    struct Data {
        render::graph::BufferHandle vpls, out;
    };
    const VkDeviceAddress av = vpls.address(), ao = out.address();
    const VkBuffer vb = vpls.handle();
    g.add_pass<Data>(
        "lgh-stream",
        [&](render::graph::Builder& b, Data& d) {
            d.vpls = b.read(hv, render::graph::Access::storage_read_compute);
            d.out = b.write(ho, render::graph::Access::storage_write_compute);
        },
        [=](render::graph::PassContext& pc, const Data&) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*p);
            cmd.bindings(vk::Bindings().buffer(0, vb));
            struct Push {
                uint64_t vpls, out;
                uint32_t n, pad;
            } push{av, ao, n, 0};
            cmd.push_constants(&push, p->push_constant_size());
            cmd.dispatch_linear(n);
        });
    GL_TRY(g.compile());
    GL_TRY_ASSIGN(auto ex, be.execute(g));
    return ex.timings.at(0).gpu_ms;
}

std::string level_of(const std::string& pass) {
    for (const char* prefix : {"lgh-gather-", "lgh-scatter-all-"})
        if (pass.rfind(prefix, 0) == 0) return pass.substr(std::string(prefix).size());
    if (pass == "lgh-level1") return "1";
    return "";
}

rt::Status bench_lgh_build(const cli::BenchArgs& args, cli::BenchReport& report) {
    GL_TRY_ASSIGN(auto ctx, vk::Context::create({}));
    report.device = ctx->info().describe();
    render::passes::PipelineCache cache(*ctx);
    std::vector<uint32_t> sizes = args.quick ? std::vector<uint32_t>{1000, 10000}
                                             : std::vector<uint32_t>{1000, 10000, 100000, 1000000};
    if (args.settings.is_set("vpl.count")) sizes.push_back(uint32_t(args.settings.integer("vpl.count")));
    const int reps = std::max(1, args.repetitions);
    uint32_t vertices_1m = 0;   // stored vertices of the 1M build (extrapolated to 10M below)

    for (const uint32_t n : sizes) {
        const auto vpls = lgh::synthetic_room_vpls(n, 7);
        GL_TRY_ASSIGN(lgh::VplBuffers bufs, lgh::upload_vpls(*ctx, vpls, n, n));
        GL_TRY_ASSIGN(vk::Buffer stream_out, vk::Buffer::create(*ctx, {uint64_t(n) * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                                       vk::MemoryUsage::gpu, "stream.out"}));
        std::vector<Config> configs;
        configs.push_back({"gather", {}});
        configs.push_back({"gather-fixed", {}});
        configs.back().params.accumulation = lgh::Accumulation::fixed64;
        if (n <= 100000) {
            configs.push_back({"scatter-all", {}});
            configs.back().params.mode = lgh::BuildMode::scatter_all;
        }
        const bool stream = n >= 1000000;
        std::vector<std::unique_ptr<lgh::LghStorage>> storages;
        std::vector<std::unique_ptr<lgh::LghRunner>> runners;
        for (size_t c = 0; c < configs.size(); ++c) {
            storages.push_back(std::make_unique<lgh::LghStorage>());
            runners.push_back(std::make_unique<lgh::LghRunner>(*ctx, cache));
        }
        std::vector<std::map<std::string, std::vector<double>>> times(configs.size());
        std::vector<std::vector<std::string>> order(configs.size());
        std::vector<shared::LghHeader> headers(configs.size());
        std::vector<double> stream_ms;
        render::graph::VulkanBackend stream_backend(*ctx);
        for (int round = 0; round <= reps; ++round) {   // round 0: warm-up (and storage fit)
            for (size_t c = 0; c < configs.size(); ++c) {
                GL_TRY_ASSIGN(lgh::LghRun run, runners[c]->build(bufs.vpls, bufs.count, n, *storages[c], configs[c].params));
                headers[c] = run.header;
                if (round == 0) {
                    for (const auto& t : run.timings) order[c].push_back(t.name);
                    continue;
                }
                double total = 0;
                for (const auto& t : run.timings) {
                    times[c][t.name].push_back(t.gpu_ms);
                    total += t.gpu_ms;
                }
                times[c]["total"].push_back(total);
            }
            if (stream) {
                GL_TRY_ASSIGN(const double ms, run_stream(cache, stream_backend, bufs.vpls, stream_out, n));
                if (round > 0) stream_ms.push_back(ms);
            }
        }
        // Rows: one per configuration with totals, bytes and per-pass medians.
        std::map<std::string, double> total_of;
        for (size_t c = 0; c < configs.size(); ++c) {
            const shared::LghHeader& h = headers[c];
            const double total = cli::median(times[c]["total"]);
            total_of[configs[c].name] = total;
            const uint64_t scratch = lgh::lgh_scratch_bytes(storages[c]->capacity(), configs[c].params, n);
            const uint64_t used = uint64_t(h.vertices) * (4 + lgh::sums_bytes_per_vertex(configs[c].params.accumulation) +
                                                          sizeof(shared::GridLight));
            cli::BenchRow row{{"vpls", double(n)},
                              {"build", configs[c].name},
                              {"total_ms", total},
                              {"levels", double(h.levels)},
                              {"cells", double(h.cells)},
                              {"vertices", double(h.vertices)},
                              {"lights", double(h.lights)},
                              {"heavy_vertices", double(h.heavy_vertices)},
                              {"storage_bytes_per_vpl", double(storages[c]->bytes()) / n},
                              {"used_bytes_per_vpl", double(used) / n},
                              {"scratch_bytes_per_vpl", double(scratch) / n}};
            for (const std::string& pass : order[c]) row.emplace_back(pass + "_ms", cli::median(times[c][pass]));
            report.rows.push_back(row);
            if (n == 1000000 && c == 0) {
                report.figure("bytes_per_vpl_1m", double(storages[c]->bytes()) / n);
                report.figure("scratch_bytes_per_vpl_1m", double(scratch) / n);
                vertices_1m = h.vertices;
            }
        }
        // The deterministic option's cost: fixed point (int64) over float, total build.
        if (total_of.count("gather-fixed") && total_of["gather"] > 0) {
            const double r = total_of["gather-fixed"] / total_of["gather"];
            report.rows.push_back({{"vpls", double(n)}, {"fixed_over_float", r}});
            if (n == 100000) report.figure("fixed_over_float_100k", r);
            if (n == 1000000) report.figure("fixed_over_float_1m", r);
        }
        // Per-level rows: gather vs scatter-all.
        if (total_of.count("scatter-all")) {
            const size_t gi = 0, si = 2;
            std::map<std::string, double> g_level, s_level;
            for (const auto& [pass, v] : times[gi])
                if (!level_of(pass).empty()) g_level[level_of(pass)] = cli::median(v);
            for (const auto& [pass, v] : times[si])
                if (!level_of(pass).empty()) s_level[level_of(pass)] = cli::median(v);
            // Level 1 of the gather includes its sort (lgh-sort); scatter-all's cell marking is in lgh-cells.
            g_level["1"] += cli::median(times[gi]["lgh-sort"]);
            for (const auto& [lvl, sm] : s_level) {
                const double gm = g_level.count(lvl) ? g_level[lvl] : 0.0;
                report.rows.push_back({{"vpls", double(n)}, {"level", std::stod(lvl)}, {"gather_ms", gm},
                                       {"scatter_all_ms", sm}, {"scatter_over_gather", gm > 0 ? sm / gm : 0.0}});
            }
            report.rows.push_back({{"vpls", double(n)}, {"level", std::string("total")}, {"gather_ms", total_of["gather"]},
                                   {"scatter_all_ms", total_of["scatter-all"]},
                                   {"scatter_over_gather", total_of["scatter-all"] / total_of["gather"]}});
            if (n == 100000) report.figure("gather_vs_scatter_100k", total_of["scatter-all"] / total_of["gather"]);
        }
        if (stream) {
            const double s = cli::median(stream_ms);
            report.rows.push_back({{"vpls", double(n)}, {"build", std::string("stream")}, {"total_ms", s}});
            report.rows.push_back({{"vpls", double(n)}, {"build_over_stream", total_of["gather"] / s},
                                   {"fixed_over_stream", total_of["gather-fixed"] / s}});
            if (n == 1000000) report.figure("build_vs_stream_1m", total_of["gather"] / s);
        }
    }
    // 10M VPLs within 1 GiB of device memory: persistent storage + the build's scratch, computed (not built:
    // see the notes). "reserved": the storage the runner reserves before the first build (estimate_capacity);
    // "fitted": what LghStorage::fit() keeps, extrapolated from the 1M build of the same scene (on surfaces the
    // stored vertices grow with res_1^2: x4 from 1M to 10M, +10 % as fit() adds).
    {
        const uint32_t n10 = 10000000;
        for (const lgh::Accumulation acc : {lgh::Accumulation::float32, lgh::Accumulation::fixed64}) {
            lgh::LghParams p;
            p.accumulation = acc;
            const lgh::LghCapacity reserved = lgh::estimate_capacity(n10, acc);
            lgh::LghCapacity fitted = reserved;
            if (vertices_1m > 0) {
                const double r1m = shared::lgh_level_res(shared::lgh_level_count(1000000), 1) - 1.0;
                const double r10m = shared::lgh_level_res(reserved.max_levels, 1) - 1.0;
                fitted.vertices = uint32_t(double(vertices_1m) * (r10m / r1m) * (r10m / r1m) * 1.1 + 1024);
            }
            const uint64_t scratch = lgh::lgh_scratch_bytes(reserved, p, n10);
            const uint64_t res_bytes = lgh::lgh_storage_bytes(reserved) + scratch;
            const uint64_t fit_bytes = lgh::lgh_storage_bytes(fitted) + lgh::lgh_scratch_bytes(fitted, p, n10);
            const double gib = double(uint64_t(1) << 30), mib = double(uint64_t(1) << 20);
            report.rows.push_back({{"vpls", double(n10)}, {"accumulation", std::string(lgh::to_string(acc))},
                                   {"reserved_vertices", double(reserved.vertices)},
                                   {"fitted_vertices", double(fitted.vertices)},
                                   {"scratch_mib", double(scratch) / mib},
                                   {"reserved_total_mib", double(res_bytes) / mib},
                                   {"fitted_total_mib", double(fit_bytes) / mib},
                                   {"reserved_bytes_per_vpl", double(res_bytes) / n10},
                                   {"fits_1gib", std::max(res_bytes, fit_bytes) <= gib ? 1.0 : 0.0}});
            const std::string sfx = acc == lgh::Accumulation::float32 ? "" : "_fixed";
            report.figure("device_mib_10m" + sfx, double(std::max(res_bytes, fit_bytes)) / mib);
            report.figure("fits_1gib_10m" + sfx, std::max(res_bytes, fit_bytes) <= gib ? 1.0 : 0.0);
        }
        report.notes.push_back("10M: computed from lgh_storage_bytes + lgh_scratch_bytes (the VPL buffer itself, "
                               "48 B a VPL, is L1's and not counted); a 10M build is not run by default: `--set "
                               "vpl.count=10000000` runs one (tens of seconds a build here; its rows give the "
                               "measured storage and scratch bytes per VPL)");
    }
    report.notes.push_back("deterministic option: lgh.deterministic=off by default (float raw sums, already "
                           "bit-identical from build to build because the gather uses no atomics and a fixed "
                           "summation order); on = int64 fixed point, which is also independent of the VPL order "
                           "and bit-identical to the CPU mirror, at the cost in fixed_over_float_* and 2x the "
                           "raw-sum memory (160 vs 80 B a vertex)");
    report.notes.push_back("synthetic room VPLs (render/lgh/synthetic.h, seed 7); sizes 1K/10K/100K/1M");
    report.notes.push_back("times: frame-graph per-pass timings (lavapipe: host clock around one submission per pass); "
                           "build = sum of the build's passes");
    report.notes.push_back(rt::str("configurations alternate within each round; medians of ", reps,
                                   " rounds after one warm-up round (which also fits the storage)"));
    report.notes.push_back("per-level rows: gather level 1 = lgh-sort + lgh-level1; scatter-all level l = lgh-scatter-all-l "
                           "(level 1 includes clearing the sums); both share lgh-bounds, lgh-cells and lgh-compact");
    return {};
}

}  // namespace

GL_REGISTER_BENCH("lgh-build", "GPU LGH build: gather vs scatter-all, 1M build vs a streaming pass, bytes per VPL (issue L2)",
                  bench_lgh_build);
