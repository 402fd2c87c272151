// The configurations `gridlight report error-vs-time` runs: a method (lgh, ir) and its settings. The default sweep
// spans the LGH's trade-offs (VPL count, α 1 / 2 (and 4 at 100K and 1M), k, interleaving, temporal filtering;
// 25 configurations) with brute-force IR with visibility
// as the baseline; a JSON file replaces it:
//   {"configs": [{"name": "...", "method": "lgh"|"ir", "settings": {"key": value, ...}, "frames": N}, ...]}
// "frames" (default 1, at most 256): N > 1 renders N frames of the static view with the temporal filter on and the
// same VPLs, and measures the last frame's error and the median frame time.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "runtime/error.h"

namespace cli::report {

struct SweepConfig {
    std::string name;
    std::string method;                          // "lgh" or "ir"
    std::map<std::string, std::string> settings; // --set key=value on top of the report's own
    int frames = 1;                              // > 1: a temporally filtered sequence of this many frames
};

std::vector<SweepConfig> default_sweep();

// Errors name the file, the config (by index and name) and the field.
rt::Result<std::vector<SweepConfig>> load_sweep(const std::string& path);

}  // namespace cli::report
