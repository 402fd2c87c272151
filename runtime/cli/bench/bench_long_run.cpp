// `gridlight bench long-run` (issue R1): the animated `arena` built-in scene (orbiting point lights, the rolling
// ball, the camera path; the sun also emits VPLs, so every frame regenerates the VPLs, rebuilds the LGH and runs
// the splat, shadow trace, temporal filter and denoise) rendered frame after frame on the GPU path with the
// Khronos validation layer on. Reports memory after a warm-up of 100 frames
// against the end: RSS (/proc/self/statm), the malloc heap in use (mallinfo2, all arenas), the device memory the
// allocator holds; the validation layer's warnings and errors; the wall time.
//
//   gridlight bench long-run                 10,000 frames at 128x128 (the documented long run)
//   gridlight bench long-run --quick         1,000 frames at 64x64 (the ctest version's size)
//   --size WxH                               another size; GRIDLIGHT_LONG_RUN_FRAMES=N another frame count
//   --set key=value                          settings over the scene's (e.g. vpl.count)
//   GRIDLIGHT_LONG_RUN_VALIDATION=off|on|sync  the validation layer: none, on (default: core checks, no
//                                            synchronization validation) or with synchronization validation. Debian
//                                            12's layer (1.3.239) keeps syncval state for every command buffer ever
//                                            submitted (~80 KiB a frame here, all inside libVkLayer_khronos_validation,
//                                            heaptrack), so `sync` measures the layer's growth, not ours.
// Progress goes to stderr every 500 frames (frame, RSS, heap, device memory), the JSON to stdout at the end.
#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "ecs/components/directional_light.h"
#include "ecs/components/vpl_emitter.h"
#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "render/vk/context.h"
#include "render/vk/memory.h"
#include "runtime/cli/bench/bench.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/scene_file.h"

namespace {

constexpr uint64_t k_warmup = 100;
constexpr double k_mib = 1048576.0;

uint64_t resident_bytes() {
    FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    unsigned long long size = 0, resident = 0;
    const int n = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    return n == 2 ? resident * static_cast<uint64_t>(sysconf(_SC_PAGESIZE)) : 0;
}

uint64_t heap_in_use_bytes() {
    const struct mallinfo2 mi = mallinfo2();
    return static_cast<uint64_t>(mi.uordblks) + static_cast<uint64_t>(mi.hblkhd);
}

bool same(const render::vk::MemoryStats& a, const render::vk::MemoryStats& b) {
    return a.device_bytes == b.device_bytes && a.used_bytes == b.used_bytes && a.device_allocations == b.device_allocations;
}

rt::Status bench_long_run(const cli::BenchArgs& args, cli::BenchReport& report) {
    const int w = args.width > 0 ? args.width : (args.quick ? 64 : 128);
    const int h = args.height > 0 ? args.height : (args.quick ? 64 : 128);
    uint64_t frames = args.quick ? 1000 : 10000;
    if (const char* env = std::getenv("GRIDLIGHT_LONG_RUN_FRAMES")) {
        char* end = nullptr;
        const unsigned long long n = std::strtoull(env, &end, 10);
        if (!end || *end || n <= k_warmup || n > 100000000ull)
            return rt::Error{rt::str("GRIDLIGHT_LONG_RUN_FRAMES '", env, "': expected a frame count above ", k_warmup)};
        frames = n;
    }

    GL_TRY_ASSIGN(rt::Scene scene, rt::load_scene("arena"));
    ecs::Entity sun = ecs::null;
    for (auto [e, l] : scene.registry.view<ecs::DirectionalLight>().each()) {
        (void)l;
        sun = e;
    }
    if (sun == ecs::null) return rt::Error{"long-run: the arena has no directional light to emit VPLs from"};
    ecs::VplEmitter em;
    em.path_budget = 512;
    em.max_bounces = 2;
    em.seed = 7;
    scene.registry.emplace<ecs::VplEmitter>(sun, em);

    render::vk::ContextOptions co;
    co.app_name = "gridlight-long-run";
    co.validation = true;
    co.sync_validation = false;
    std::string validation = "on";
    if (const char* env = std::getenv("GRIDLIGHT_LONG_RUN_VALIDATION")) {
        validation = env;
        if (validation != "off" && validation != "on" && validation != "sync")
            return rt::Error{rt::str("GRIDLIGHT_LONG_RUN_VALIDATION '", env, "': expected off, on or sync")};
        co.validation = validation != "off";
        co.sync_validation = validation == "sync";
    }
    GL_TRY_ASSIGN(auto ctx, render::vk::Context::create(co));
    report.device = ctx->info().describe();
    GL_TRY_ASSIGN(auto renderer, render::GpuRenderer::create(*ctx));

    rt::Settings overrides;
    GL_TRY(overrides.set("temporal", "auto"));   // as a sequence (--frames N): on from frame 1
    overrides.merge(args.settings);
    render::Extractor extractor;

    uint64_t rss_warm = 0, heap_warm = 0, rss_max = 0, heap_max = 0, heap_min = ~0ull, dev_changes = 0;
    uint64_t rss_1000 = 0;
    render::vk::MemoryStats dev_warm{}, dev = {};
    double vpls = 0;
    std::vector<std::pair<std::string, double>> pass_ms;   // summed over the frames after the warm-up
    const auto start = std::chrono::steady_clock::now();
    auto seconds_since = [](std::chrono::steady_clock::time_point t) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
    };
    auto block_start = start;
    for (uint64_t i = 0; i < frames; ++i) {
        const double dt = scene.frame_seconds;
        const ecs::FrameContext fc{i, i ? dt : 0.0, double(i) * dt};
        rt::animate(scene.registry, fc);
        render::ExtractRequest req;
        req.width = w;
        req.height = h;
        req.frame = i;
        req.time = fc.time;
        req.overrides = overrides;
        auto snap = extractor.extract(scene, req);
        if (!snap) return rt::Error{rt::str("long-run: frame ", i, ": ", snap.error().message)};
        auto out = renderer->render(*snap, {});
        if (!out) return rt::Error{rt::str("long-run: frame ", i, ": ", out.error().message)};
        if (i >= k_warmup)
            for (const render::PassTiming& p : out->passes) {
                auto it = std::find_if(pass_ms.begin(), pass_ms.end(), [&](const auto& e) { return e.first == p.name; });
                if (it == pass_ms.end()) pass_ms.emplace_back(p.name, p.gpu_ms);
                else it->second += p.gpu_ms;
            }
        if (auto it = out->counters.find("vpl.count"); it != out->counters.end()) vpls = it->second;

        const uint64_t rss = resident_bytes(), heap = heap_in_use_bytes();
        dev = ctx->allocator().stats();
        if (i + 1 == k_warmup) {
            rss_warm = rss;
            heap_warm = heap;
            dev_warm = dev;
        } else if (i + 1 > k_warmup) {
            rss_max = std::max(rss_max, rss);
            heap_max = std::max(heap_max, heap);
            heap_min = std::min(heap_min, heap);
            if (!same(dev, dev_warm)) dev_changes++;
        }
        if (i + 1 == 1000) rss_1000 = rss;
        if ((i + 1) % 100 == 0) {
            const double block_ms = 1000.0 * seconds_since(block_start) / 100.0;
            block_start = std::chrono::steady_clock::now();
            report.rows.push_back({{"frame", double(i + 1)},
                                   {"rss_mib", rss / k_mib},
                                   {"heap_mib", heap / k_mib},
                                   {"device_mib", dev.device_bytes / k_mib},
                                   {"device_allocations", double(dev.device_allocations)},
                                   {"device_used_mib", dev.used_bytes / k_mib},
                                   {"ms_per_frame", block_ms},
                                   {"validation_messages", double(ctx->validation_errors() + ctx->validation_warnings())}});
        }
        if ((i + 1) % 500 == 0) {
            std::fprintf(stderr, "long-run: frame %llu/%llu, %.0f s: rss %.2f MiB, heap %.3f MiB, device %.2f MiB, "
                                 "validation %d\n",
                         (unsigned long long)(i + 1), (unsigned long long)frames, seconds_since(start), rss / k_mib,
                         heap / k_mib, dev.device_bytes / k_mib, ctx->validation_errors() + ctx->validation_warnings());
            std::fflush(stderr);
        }
    }
    const double seconds = seconds_since(start);
    const uint64_t rss_end = resident_bytes(), heap_end = heap_in_use_bytes();

    report.figure("frames", double(frames));
    report.figure("width", w);
    report.figure("height", h);
    report.figure("warmup_frames", double(k_warmup));
    report.figure("rss_warmup_mib", rss_warm / k_mib);
    if (rss_1000) report.figure("rss_frame_1000_mib", rss_1000 / k_mib);
    report.figure("rss_end_mib", rss_end / k_mib);
    report.figure("rss_max_mib", rss_max / k_mib);
    report.figure("rss_growth_pct", 100.0 * (double(rss_max) - double(rss_warm)) / double(std::max<uint64_t>(rss_warm, 1)));
    report.figure("heap_warmup_mib", heap_warm / k_mib);
    report.figure("heap_end_mib", heap_end / k_mib);
    report.figure("heap_min_mib", heap_min / k_mib);
    report.figure("heap_max_mib", heap_max / k_mib);
    report.figure("heap_growth_bytes", double(heap_max) - double(heap_warm));
    report.figure("device_mib_warmup", dev_warm.device_bytes / k_mib);
    report.figure("device_mib_end", dev.device_bytes / k_mib);
    report.figure("device_used_mib_warmup", dev_warm.used_bytes / k_mib);
    report.figure("device_used_mib_end", dev.used_bytes / k_mib);
    report.figure("device_allocations_end", double(dev.device_allocations));
    report.figure("device_frames_changed", double(dev_changes));
    report.figure("validation_errors", ctx->validation_errors());
    report.figure("validation_warnings", ctx->validation_warnings());
    report.figure("vpls_last_frame", vpls);
    for (const auto& [name, ms] : pass_ms) report.figure("pass_ms." + name, ms / double(frames - k_warmup));
    report.figure("seconds", seconds);
    report.figure("ms_per_frame", 1000.0 * seconds / double(frames));
    report.notes.push_back(rt::str("arena, sun emitting VPLs (512 paths x 2 bounces), ", w, "x", h, ", ", frames,
                                   " frames; memory compared after a warm-up of ", k_warmup,
                                   " frames (max over the rest vs the warm-up's end); "
                                   "validation ", validation == "sync" ? "+ synchronization validation on" : validation,
                                   "; pass_ms.*: mean per-pass time after the warm-up (host clock around each pass's submission on "
                                   "lavapipe); one row per 100 frames (ms_per_frame: wall clock, mean of those 100)"));
    return {};
}

GL_REGISTER_BENCH("long-run", "R1: 10,000 animated arena frames at 128x128: RSS, heap and device memory, validation",
                  bench_long_run);

}  // namespace
