// Fuzz target: JSON scene files (runtime/scene/scene_file.h). Any input must give a Scene or an Error, never a
// crash, a sanitizer report, a hang or an unbounded allocation. When a file loads, saving the scene and loading
// the saved file must succeed too (save_scene_file documents which scenes it cannot write; those are skipped).
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "runtime/scene/scene_file.h"
#include "tests/fuzz/fuzz_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool quiet = (fuzz::quiet_logs(), true);
    (void)quiet;
    if (size > (1u << 20)) return -1;  // scene files are small; big inputs only slow the search down
    const std::string path = fuzz::write_scratch("scene", ".json", data, size);
    auto scene = rt::load_scene_file(path);
    if (!scene) {
        if (scene.error().message.empty()) std::abort();  // every error says what went wrong
        return 0;
    }
    const std::string saved = fuzz::write_scratch("saved", ".json", nullptr, 0);
    if (auto st = rt::save_scene_file(*scene, saved); !st) return 0;
    auto again = rt::load_scene_file(saved);
    if (!again) {
        std::fprintf(stderr, "a saved scene file does not load: %s\n", again.error().message.c_str());
        std::abort();
    }
    return 0;
}
