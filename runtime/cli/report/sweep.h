// The configurations `gridlight report error-vs-time` runs: a method (lgh, ir) and its settings. The default sweep
// spans the LGH's trade-offs (VPL count, α, k) with brute-force IR with visibility as the baseline; a JSON file
// replaces it: {"configs": [{"name": "...", "method": "lgh"|"ir", "settings": {"key": value, ...}}, ...]}.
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
};

std::vector<SweepConfig> default_sweep();

// Errors name the file, the config (by index and name) and the field.
rt::Result<std::vector<SweepConfig>> load_sweep(const std::string& path);

}  // namespace cli::report
