// Long run (issue R1): 1,000 frames of the animated arena at 64x64 on the GPU path with the Khronos validation
// layer on, the sun emitting VPLs so that every frame runs every pass of the indirect path (the point lights move
// every frame, so the VPLs are regenerated and the LGH is rebuilt each frame). After a warm-up of 300 frames:
//   - resident memory (RSS, /proc/self/statm) at the end of any later frame is at most 1 % above the warm-up's;
//   - the malloc heap in use (mallinfo2, all arenas) does not trend: the mean of the last 100 frames is within
//     256 KiB of the mean of frames 300..399 (a leak of ~400 bytes a frame would show; RSS alone would not show
//     it for long, and glibc keeps RSS at its high-water mark since trimming is off, rt::tune_process_for_vulkan);
//   - device memory is flat: the VkDeviceMemory bytes and allocation count stay exactly the warm-up's, and the
//     bytes sub-allocated to resources stay within 1 % of the warm-up's largest value (they move by a few hundred
//     bytes as content-sized transients follow the VPL count);
//   - the validation layer reports no warning and no error.
// This binary makes its own context WITHOUT synchronization validation: the layer of Debian 12
// (vulkan-validationlayers 1.3.239) keeps syncval state for every command buffer ever submitted (~80 KiB a frame
// here, heaptrack: all of it under libVkLayer_khronos_validation.so from vkAllocateCommandBuffers), which would
// hide any growth of ours. The arena's frames run under synchronization validation in reliability_tests
// (determinism_test.cpp, test::GpuTest). The 10,000-frame run at 128x128 is `gridlight bench long-run`.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <numeric>

#include "render/gpu_renderer.h"
#include "render/vk/context.h"
#include "render/vk/memory.h"
#include "tests/reliability/arena_sequence.h"

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool k_asan = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool k_asan = true;
#else
constexpr bool k_asan = false;
#endif
#else
constexpr bool k_asan = false;
#endif

// Under ASan lavapipe runs several times slower and freed blocks sit in the quarantine (RSS and the heap mean
// nothing there; LeakSanitizer checks leaks at exit instead): fewer frames, device memory and validation only.
constexpr uint64_t k_frames = k_asan ? 200 : 1000;
// RSS is the high-water mark of a heap whose use moves by ~1.7 MiB from frame to frame (host buffers sized by the
// VPL count); its running maximum still rises in steps for the first few hundred frames (measured at 64^2: +1.2 MiB
// by frame 200, then steps of 0.75-1.0 MiB up to frame 900, +0.5 to +1.1 % over frames 100..1000 in four runs; at
// 128^2 flat from frame 1,500 to 5,500 of a 10,000-frame run), so the warm-up is 300 frames, not 100.
constexpr uint64_t k_warmup = k_asan ? 100 : 300;   // (under ASan only 200 frames, without the memory figures)
constexpr double k_rss_growth = 0.01;             // issue R1
constexpr double k_heap_trend = 256.0 * 1024.0;   // bytes, mean of the last 100 frames vs frames 100..199
constexpr double k_used_growth = 0.01;
constexpr double k_mib = 1048576.0;

double mean(const std::vector<uint64_t>& v, size_t from, size_t to) {
    return std::accumulate(v.begin() + from, v.begin() + to, 0.0) / double(to - from);
}

TEST(LongRunTest, ArenaThousandFramesKeepMemoryFlat) {
    render::vk::ContextOptions co;
    co.app_name = "gridlight-long-run-test";
    co.validation = true;
    auto ctx = render::vk::Context::create(co);
    ASSERT_TRUE(ctx) << ctx.error().message;
    auto renderer = render::GpuRenderer::create(**ctx);
    ASSERT_TRUE(renderer) << renderer.error().message;
    reliability::ArenaConfig cfg;
    cfg.width = cfg.height = 64;
    cfg.sun_vpl_paths = 512;
    cfg.sun_vpl_bounces = 2;
    cfg.settings = reliability::sequence_settings();
    auto seq = reliability::ArenaSequence::create(cfg);
    ASSERT_TRUE(seq) << seq.error().message;

    std::vector<uint64_t> rss(k_frames), heap(k_frames);
    std::vector<render::vk::MemoryStats> dev(k_frames);
    std::string passes;
    for (uint64_t i = 0; i < k_frames; ++i) {
        auto snap = (*seq)->snapshot(i);
        ASSERT_TRUE(snap) << "frame " << i << ": " << snap.error().message;
        auto out = (*renderer)->render(*snap, {});
        ASSERT_TRUE(out) << "frame " << i << ": " << out.error().message;
        if (i == 1)
            for (const auto& p : out->passes) passes += (passes.empty() ? "" : " ") + p.name;
        rss[i] = reliability::resident_bytes();
        heap[i] = reliability::heap_in_use_bytes();
        dev[i] = (*ctx)->allocator().stats();
        if ((i + 1) % 100 == 0) {
            std::printf("long-run frame %llu: rss %.2f MiB heap %.3f MiB device %.2f MiB (%u allocations, %.4f MiB used)\n",
                        (unsigned long long)(i + 1), rss[i] / k_mib, heap[i] / k_mib, dev[i].device_bytes / k_mib,
                        dev[i].device_allocations, dev[i].used_bytes / k_mib);
            std::fflush(stdout);
        }
    }
    std::printf("long-run passes of frame 1: %s\n", passes.c_str());
    // Every pass of the indirect path ran (the emitter on the sun is there to make sure of it).
    for (const char* p : {"gbuffer", "direct", "vpl-generate", "lgh-sort", "lgh-level1", "lgh-compact", "lgh-splat",
                          "shadow-trace", "temporal", "shadow-denoise", "compose"})
        EXPECT_NE((" " + passes + " ").find(rt::str(" ", p, " ")), std::string::npos)
            << "no pass '" << p << "' in frame 1: " << passes;

    const size_t w = k_warmup - 1;   // the warm-up's last frame
    const uint64_t rss_max = *std::max_element(rss.begin() + w + 1, rss.end());
    const double rss_growth = (double(rss_max) - double(rss[w])) / double(rss[w]);
    const double heap_early = mean(heap, w + 1, w + 101), heap_late = mean(heap, k_frames - 100, k_frames);
    uint64_t used_warm_max = 0, used_max = 0, dev_frames_off = 0, first_off = 0;
    for (size_t i = w / 2; i <= w; ++i) used_warm_max = std::max<uint64_t>(used_warm_max, dev[i].used_bytes);
    for (size_t i = w + 1; i < k_frames; ++i) {
        used_max = std::max<uint64_t>(used_max, dev[i].used_bytes);
        if (dev[i].device_bytes != dev[w].device_bytes || dev[i].device_allocations != dev[w].device_allocations)
            if (dev_frames_off++ == 0) first_off = i;
    }
    std::printf("long-run %llu frames at 64x64 (warm-up %llu): rss %.2f -> max %.2f MiB (%+.3f %%), heap mean %.3f (frames "
                "%llu..%llu) -> %.3f MiB (last 100, %+.1f KiB), device %.2f MiB in %u allocations (frames off: %llu), used "
                "max %.4f -> %.4f MiB, validation %d errors %d warnings\n",
                (unsigned long long)k_frames, (unsigned long long)k_warmup, rss[w] / k_mib, rss_max / k_mib,
                100.0 * rss_growth, heap_early / k_mib, (unsigned long long)k_warmup, (unsigned long long)k_warmup + 99,
                heap_late / k_mib, (heap_late - heap_early) / 1024.0,
                dev[w].device_bytes / k_mib, dev[w].device_allocations, (unsigned long long)dev_frames_off,
                used_warm_max / k_mib, used_max / k_mib, (*ctx)->validation_errors(), (*ctx)->validation_warnings());
    if (!k_asan) {
        EXPECT_LE(rss_growth, k_rss_growth) << "RSS grew from " << rss[w] << " to " << rss_max << " bytes";
        EXPECT_LE(heap_late - heap_early, k_heap_trend)
            << "the malloc heap in use grew from a mean of " << heap_early << " to " << heap_late << " bytes";
    }
    EXPECT_EQ(dev_frames_off, 0u) << "VkDeviceMemory differed from the warm-up's (" << dev[w].device_bytes << " bytes, "
                                  << dev[w].device_allocations << " allocations) first at frame " << first_off;
    EXPECT_LE(double(used_max), double(used_warm_max) * (1.0 + k_used_growth))
        << "device memory handed to resources grew from " << used_warm_max << " to " << used_max << " bytes";
    EXPECT_EQ((*ctx)->validation_errors(), 0);
    EXPECT_EQ((*ctx)->validation_warnings(), 0);
    for (const std::string& m : (*ctx)->validation_messages()) ADD_FAILURE() << m;
}

}  // namespace
