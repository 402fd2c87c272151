// `gridlight report error-vs-time`: each configuration of a sweep rendered on this machine, its time (the GPU
// frame graph's per-pass times of the indirect-light passes: VPL generation, the LGH build, splat, shadow samples
// and denoising, or brute-force IR), and its error against two references: the CPU path tracer (the total error,
// VPL and clamping bias included) and, for the LGH, brute-force IR with visibility on the same VPLs (the LGH's own
// approximation error, on a pixel subset when the full image would cost too many rays). Writes
// results.csv, results.json, summary.md and, with matplotlib, error_vs_time.png (log-log, Pareto fronts marked).
#pragma once
#include <string>
#include <vector>

#include "runtime/cli/report/sweep.h"
#include "runtime/error.h"
#include "runtime/settings.h"

namespace cli::report {

struct ErrorVsTimeOptions {
    std::string scene = "cornell";
    std::string out_dir = "out/report";
    int width = 128, height = 128;
    std::vector<SweepConfig> sweep = default_sweep();
    rt::Settings base;                 // --set on top of the report's own settings
    uint32_t reference_spp = 4096;     // path-traced reference
    int timing_frames = 3;             // frames per configuration (new VPLs each); the median time
    double ir_rays_budget = 4e7;       // brute-force-with-visibility rays for one LGH approximation-error reference
    uint32_t compensation_spp = 32;    // gather directions per pixel of the clamping table's bias compensation
    std::string cache_dir;             // converged references ("" = none)
    std::string plot_script;           // scripts/plot_error_vs_time.py ("" = no plots)
    bool validation = false;           // Vulkan validation layer on; any message fails the report
};

rt::Status run_error_vs_time(const ErrorVsTimeOptions& options);

}  // namespace cli::report
