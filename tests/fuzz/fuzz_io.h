// Helpers shared by the fuzz targets: the loaders read files, so each input is written to a per-process
// scratch file first (in $TMPDIR or /tmp, removed at exit).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>

namespace fuzz {

// Writes `data` to a scratch file named "gridlight-fuzz-<pid>-<tag><extension>" and returns its path.
// The same path is reused by every call with the same tag and extension.
std::string write_scratch(const std::string& tag, const std::string& extension, const uint8_t* data, size_t size);

// Makes the logs quiet (the loaders warn about odd but valid input; at millions of executions that is noise).
void quiet_logs();

}  // namespace fuzz
