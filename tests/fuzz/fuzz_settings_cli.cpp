// Fuzz target: the command-line parser (runtime/cli/args.h) and the settings table (runtime/settings.h).
// The input is split at newlines into argv elements; they are parsed with an option list shaped like
// `gridlight render`'s, then every typed accessor and every --set assignment is exercised, and each line is
// also fed to Settings::set_assignment directly. Any input must give values or errors (exit code 2 for
// usage errors), never a crash or a sanitizer report; an accepted setting must read back as what was stored.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <vector>

#include "runtime/cli/args.h"
#include "runtime/settings.h"

namespace {

const std::vector<cli::OptionSpec> k_specs = {
    {"scene", "NAME|FILE", "", false}, {"out", "PREFIX", "", false},   {"size", "WxH", "", false},
    {"backend", "gpu|cpu", "", false}, {"frames", "N", "", false},      {"out-every", "", "", false},
    {"set", "KEY=VALUE", "", true},    {"stats", "FILE.json", "", false}, {"export", "STAGE", "", true},
    {"validation", "", "", false},
};

void check_settings(const rt::Settings& s) {
    // Every stored value reads back through its typed accessor without failing, and the normalised text of
    // an accepted value is itself accepted again (what --stats and golden records write must load).
    for (const auto& [key, text] : s.explicit_values()) {
        const rt::SettingSpec* spec = rt::find_setting(key);
        if (!spec) std::abort();
        rt::Settings again;
        if (!again.set(key, text)) std::abort();
        if (again.text(key) != text) std::abort();
        switch (spec->type) {
        case rt::SettingType::boolean: (void)s.boolean(key); break;
        case rt::SettingType::integer: {
            const long long v = s.integer(key);
            if (v < spec->min || v > spec->max) std::abort();
            break;
        }
        case rt::SettingType::real: {
            const double v = s.real(key);
            if (!(v >= spec->min && v <= spec->max)) std::abort();
            break;
        }
        case rt::SettingType::choice: (void)s.choice(key); break;
        }
    }
    (void)s.effective_values();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 4096) return -1;
    std::vector<std::string> words(1, "render");
    words.emplace_back();
    for (size_t i = 0; i < size; ++i) {
        if (data[i] == '\n') words.emplace_back();
        else words.back().push_back(static_cast<char>(data[i]));
    }
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>("gridlight"));
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    const int argc = static_cast<int>(argv.size()) - 1;

    auto args = cli::parse_args("render", k_specs, argc, argv.data(), 2);
    if (!args) {
        if (args.error().exit_code != 2 || args.error().message.empty()) std::abort();
    } else {
        if (auto sz = args->size("size", 512, 512); sz)
            if (sz->first < 1 || sz->second < 1 || sz->first > 16384 || sz->second > 16384) std::abort();
        if (auto n = args->integer("frames", 1, 1, 1000000); n)
            if (*n < 1 || *n > 1000000) std::abort();
        (void)args->get("scene", "cornell");
        (void)args->all("export");
        (void)args->positionals();
        rt::Settings s;
        for (const std::string& kv : args->all("set"))
            if (auto st = s.set_assignment(kv); !st && st.error().exit_code != 2) std::abort();
        check_settings(s);
    }
    rt::Settings direct;
    for (size_t i = 2; i < words.size(); ++i) (void)direct.set_assignment(words[i], "fuzz");
    check_settings(direct);
    return 0;
}
