#include "runtime/cli/report/sweep.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>

#include "runtime/cli/frame_figures.h"
#include "runtime/settings.h"

namespace cli::report {
namespace {

std::string vpl_label(double v) {
    return v >= 1e6 ? std::to_string(int(v / 1e6)) + "M" : std::to_string(int(v / 1e3)) + "K";
}

}  // namespace

std::vector<SweepConfig> default_sweep() {
    std::vector<SweepConfig> s;
    for (double vpls : {1e3, 1e4, 1e5, 1e6})
        for (const char* alpha : {"1", "2"})
            for (const char* k : {"1", "4"})
                s.push_back({rt::str("lgh ", vpl_label(vpls), " a", alpha, " k", k), "lgh",
                             {{"vpl.count", cli::cornell_vpl_slots(vpls)}, {"lgh.alpha", alpha}, {"shadow.samples", k}}});
    // Interleaved sampling (4x4 tiles) and 16 temporally filtered frames on the larger hierarchies.
    for (double vpls : {1e5, 1e6}) {
        const std::map<std::string, std::string> a2k4 = {
            {"vpl.count", cli::cornell_vpl_slots(vpls)}, {"lgh.alpha", "2"}, {"shadow.samples", "4"}};
        std::map<std::string, std::string> n4 = a2k4;
        n4["interleave"] = "4";
        s.push_back({rt::str("lgh ", vpl_label(vpls), " a2 k4 n4"), "lgh", n4});
        s.push_back({rt::str("lgh ", vpl_label(vpls), " a2 k4 t16"), "lgh", a2k4, 16});
        // The accurate end: alpha 4 (about 4x the alpha-2 splat at 1M VPLs; with 1M VPLs at 128^2 it is the
        // only configuration whose total error went below brute force with 10K VPLs: 0.0102 and 0.0105 in two
        // runs, against 0.0106).
        std::map<std::string, std::string> a4 = a2k4;
        a4["lgh.alpha"] = "4";
        s.push_back({rt::str("lgh ", vpl_label(vpls), " a4 k4"), "lgh", a4});
    }
    for (double vpls : {1e3, 3e3, 1e4})
        s.push_back({rt::str("ir ", vpl_label(vpls)), "ir", {{"vpl.count", cli::cornell_vpl_slots(vpls)}}});
    return s;
}

rt::Result<std::vector<SweepConfig>> load_sweep(const std::string& path) {
    std::ifstream in(path);
    if (!in) return rt::Error{rt::str(path, ": cannot open the sweep file")};
    nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) return rt::Error{rt::str(path, ": not valid JSON")};
    if (!j.is_object() || !j.contains("configs") || !j["configs"].is_array() || j["configs"].empty())
        return rt::Error{rt::str(path, ": expected an object with a non-empty array \"configs\"")};
    std::vector<SweepConfig> out;
    for (size_t i = 0; i < j["configs"].size(); ++i) {
        const nlohmann::json& c = j["configs"][i];
        const std::string where = rt::str(path, ": configs[", i, "]");
        if (!c.is_object()) return rt::Error{rt::str(where, ": expected an object")};
        SweepConfig sc;
        if (!c.contains("name") || !c["name"].is_string()) return rt::Error{rt::str(where, ".name: expected a string")};
        sc.name = c["name"].get<std::string>();
        if (!c.contains("method") || !c["method"].is_string())
            return rt::Error{rt::str(where, " (", sc.name, ").method: expected \"lgh\" or \"ir\"")};
        sc.method = c["method"].get<std::string>();
        if (sc.method != "lgh" && sc.method != "ir")
            return rt::Error{rt::str(where, " (", sc.name, ").method: '", sc.method, "' is not \"lgh\" or \"ir\"")};
        if (c.contains("settings")) {
            if (!c["settings"].is_object()) return rt::Error{rt::str(where, " (", sc.name, ").settings: expected an object")};
            rt::Settings check;
            for (const auto& [k, v] : c["settings"].items()) {
                const std::string value = v.is_string() ? v.get<std::string>() : v.dump();
                if (auto st = check.set(k, value); !st)
                    return rt::Error{rt::str(where, " (", sc.name, ").settings.", k, ": ", st.error().message)};
                sc.settings[k] = value;
            }
        }
        if (c.contains("frames")) {
            if (!c["frames"].is_number_integer() || c["frames"].get<long long>() < 1 || c["frames"].get<long long>() > 256)
                return rt::Error{rt::str(where, " (", sc.name, ").frames: expected an integer from 1 to 256")};
            sc.frames = c["frames"].get<int>();
        }
        out.push_back(std::move(sc));
    }
    return out;
}

}  // namespace cli::report
