#include "tests/fuzz/fuzz_io.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <unistd.h>

#include "runtime/log.h"

namespace fuzz {
namespace {

// The scratch files, removed when the process exits normally.
struct Scratch {
    std::set<std::string> paths;
    ~Scratch() {
        std::error_code ec;
        for (const std::string& p : paths) std::filesystem::remove(p, ec);
    }
};

Scratch& scratch() {
    static Scratch s;
    return s;
}

std::string temp_root() {
    const char* t = std::getenv("TMPDIR");
    return t && *t ? t : "/tmp";
}

}  // namespace

std::string write_scratch(const std::string& tag, const std::string& extension, const uint8_t* data, size_t size) {
    const std::string path = temp_root() + "/gridlight-fuzz-" + std::to_string(::getpid()) + "-" + tag + extension;
    scratch().paths.insert(path);
    FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) std::abort();  // the harness itself failed, not the code under test
    if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
    std::fclose(f);
    return path;
}

void quiet_logs() { rt::set_log_level(rt::LogLevel::error); }

}  // namespace fuzz
