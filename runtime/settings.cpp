#include "runtime/settings.h"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace rt {
namespace {

using T = SettingType;

// The one table. Keys are added by the features that read them.
const SettingSpec k_table[] = {
    {"gi", T::choice, "lgh", 0, 0, "direct|ir|lgh|pathtrace",
     "global illumination: direct only, brute-force instant radiosity, Lighting Grid Hierarchy, CPU path tracer"},
    {"vpl.count", T::integer, "0", 0, 16000000, "",
     "VPL budget: every emitter's paths scaled so that paths x max bounces = this (0 = the emitters' own budgets, "
     "100002 slots for cornell); slots a path does not reach stay empty (cornell fills about 62 %; --stats tells)"},
    {"vpl.capacity", T::integer, "3355443", 1, 3355443, "",
     "most VPLs kept (one 128 MiB storage buffer of 40-byte VPLs); VPLs beyond it are counted as overflow"},
    {"lgh.alpha", T::real, "1", 0.25, 16, "", "blending radius factor, r = alpha * h"},
    {"lgh.min_level", T::integer, "1", 0, 1, "", "finest level drawn (0 = raw VPLs near the receiver)"},
    {"lgh.tile_cull", T::boolean, "on", 0, 0, "",
     "shrink each light's splat quad to the 4x4-pixel tiles whose receivers' bounding box comes within its support (the same "
     "image, fewer rasterised fragments; off for comparisons)"},
    {"lgh.epsilon", T::real, "0.01", 0, 1, "", "G-term bound epsilon as a fraction of the scene radius"},
    {"lgh.shadows", T::boolean, "on", 0, 0, "", "visibility of the indirect (LGH) light"},
    {"lgh.build", T::choice, "gather", 0, 0, "gather|scatter-all",
     "LGH build: gather (VPLs sorted by cell, level 1 gathered per vertex, upper levels gathered without atomics) "
     "or scatter-all (the baseline: every VPL into every level with native float atomics)"},
    {"lgh.deterministic", T::boolean, "off", 0, 0, "",
     "int64 fixed-point raw sums: bit-identical hierarchies across builds, devices, VPL orders and the CPU mirror"},
    {"lgh.update", T::boolean, "off", 0, 0, "",
     "dynamic LGH update (implies fixed-point sums): when only some emitters change, trace only their light paths again "
     "and update the hierarchy in place from their old and new VPLs instead of rebuilding it (bit-identical to a rebuild "
     "on the same grid; the uncompacted VPL slots are kept across frames; GPU backend: the CPU backend rebuilds)"},
    {"direct.shadows", T::boolean, "on", 0, 0, "", "shadow rays for the direct lights"},
    {"direct.area_samples", T::integer, "16", 1, 256, "", "shadow-ray samples per area light per pixel"},
    {"direct.many_lights", T::choice, "auto", 0, 0, "auto|on|off",
     "point lights of unbounded range (range 0) as many-light members: an isotropic LGH with k-sample shadows "
     "instead of one shadow ray per light per pixel; auto = on when there are more than direct.many_lights.threshold "
     "of them. Directional, spot, area and range-limited point lights keep exact shadows in the direct pass"},
    {"direct.many_lights.threshold", T::integer, "64", 0, 16000000, "",
     "direct.many_lights=auto turns on above this many eligible point lights"},
    {"arena.lights", T::integer, "300", 0, 100000, "",
     "arena scene: small coloured point lights (their total power stays that of 300 lights)"},
    {"arena.light_range", T::real, "3", 0, 1000, "",
     "arena scene: range of its small point lights in metres (0 = unbounded, which makes them many-light members)"},
    {"arena.sun_vpls", T::integer, "0", 0, 16000000, "",
     "arena scene: light paths per VPL generation from the sun (0 = the sun emits no VPLs)"},
    {"terrain.gi", T::boolean, "on", 0, 0, "", "height-field GI on terrain entities (sky light and bounces)"},
    {"terrain.azimuths", T::integer, "32", 1, 64, "", "m, azimuth directions per receiver for sky light and bounces"},
    {"terrain.samples_per_level", T::integer, "2", 1, 4, "", "height samples per pyramid level along an azimuth"},
    {"terrain.subsample", T::integer, "1", 1, 4, "", "visibility and radiance computed every n-th pixel (full-resolution normals)"},
    {"terrain.bounces", T::integer, "1", 0, 4, "", "bounces of indirect light between terrain points"},
    {"terrain.key_swath", T::integer, "0", 0, 8, "", "azimuths of the restricted swath for the key light (0 = none)"},
    {"shadow.samples", T::integer, "4", 1, 16, "", "k, shadow samples per pixel"},
    {"shadow.min_level", T::integer, "2", 1, 10, "", "finest grid level that takes part in shadow sampling (the raw VPLs of lgh.min_level=0 never do; finer levels get the ratio of the others)"},
    {"debug.nonfinite", T::boolean, "off", 0, 0, "", "scan every stage output for NaN/Inf after the frame and name the first stage that produced one (slow)"},
    {"debug.reverse_splat", T::boolean, "off", 0, 0, "", "draw the grid lights last to first (tests: the shadow-sample selection must not depend on the draw order)"},
    {"shadow.jitter", T::real, "0.5", 0, 1, "", "jitter scale s of the shadow-sample positions"},
    {"interleave", T::integer, "1", 1, 8, "", "n for n x n interleaved sampling (1 = off)"},
    {"interleave.depth_threshold", T::real, "0.1", 0, 10, "", "relative depth step |dz|/z that stops the interleave filter"},
    {"interleave.normal_threshold", T::real, "0.5", 0, 2, "", "1 - n_p.n_q that stops the interleave filter"},
    {"temporal", T::choice, "auto", 0, 0, "auto|on|off",
     "temporal filtering of the shadow ratio (auto: from the second frame of a sequence on, i.e. --frames N > 1 and "
     "the editor; it needs shadow samples: nothing runs with lgh.shadows=off)"},
    {"temporal.indirect", T::boolean, "off", 0, 0, "", "also accumulate the final shadowed indirect light (after the ratio denoise) with the history lengths the S and U filter chose per pixel"},
    {"temporal.max_history", T::integer, "4", 1, 1024, "", "history length cap n: the running mean turns exponential (weight 1/n) after it; short enough that a pixel whose history was dropped (moved light, disocclusion) is back to the steady error within 4 frames (raise it for static views)"},
    {"temporal.fix_frames", T::integer, "4", 0, 64, "", "pixels with at most this many frames of history (disoccluded, reset, starting) take the 3x3 mean of their surface instead of their own value"},
    {"temporal.depth_threshold", T::real, "0.05", 0, 10, "", "relative view-depth mismatch |z_prev - z|/z that rejects history (disocclusion)"},
    {"temporal.normal_threshold", T::real, "0.9", -1, 1, "", "least dot(n_prev, n) that keeps history"},
    {"temporal.clamp", T::real, "2", 0, 16, "", "history clamped to the 3x3 neighbourhood's mean +- this many standard deviations (0 = no clamp)"},
    {"temporal.light_threshold", T::real, "0.005", 0, 1000, "", "on a frame whose emitters changed (LGH rebuilt), relative change of a pixel's unshadowed splat that drops its history"},
    {"ir.bias_compensation", T::boolean, "off", 0, 0, "",
     "CPU backend (gi=ir or lgh): add the light the G-term bound drops, gathered by path tracing from each pixel "
     "(render/cpu/bias_compensation.h); the \"compensation\" image"},
    {"ir.compensation_spp", T::integer, "16", 1, 65536, "", "gather directions per pixel of ir.bias_compensation"},
    {"spp", T::integer, "64", 1, 1 << 20, "", "samples per pixel of the CPU path tracer (gi=pathtrace)"},
    {"pt.max_depth", T::integer, "64", 1, 1024, "", "most bounces of a path-tracer path (Russian roulette ends most earlier)"},
    {"gpu.memory_budget", T::integer, "0", 0, 1 << 24, "",
     "device memory a frame may need, in MiB (0 = the device's largest device-local heap); a frame over it is not "
     "started and the error names the largest resources (render/memory_budget.h)"},
    {"seed", T::integer, "0", 0, 4294967295.0, "", "base seed of every random number (counter-based hash)"},
    {"exposure", T::real, "0", -32, 32, "", "exposure in stops applied before tone mapping"},
};

bool parse_bool(std::string_view v, bool& out) {
    if (v == "on" || v == "true" || v == "1" || v == "yes") { out = true; return true; }
    if (v == "off" || v == "false" || v == "0" || v == "no") { out = false; return true; }
    return false;
}

bool parse_real(std::string_view v, double& out) {
    if (v.empty()) return false;
    std::string s(v);
    char* end = nullptr;
    errno = 0;
    out = std::strtod(s.c_str(), &end);
    return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

bool parse_integer(std::string_view v, long long& out) {
    auto [p, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
    return ec == std::errc() && p == v.data() + v.size() && !v.empty();
}

std::string trim(std::string_view s) {
    size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
    return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

}  // namespace

std::span<const SettingSpec> setting_table() { return k_table; }

const SettingSpec* find_setting(std::string_view key) {
    for (const SettingSpec& s : k_table)
        if (s.key == key) return &s;
    return nullptr;
}

std::string settings_help() {
    std::ostringstream os;
    os << "settings (--set key=value; a scene file's \"settings\" object may set them too):\n";
    for (const SettingSpec& s : k_table) {
        os << "  " << s.key << " = " << s.default_value;
        switch (s.type) {
        case T::boolean: os << "  (on|off)"; break;
        case T::integer: os << "  (integer " << static_cast<long long>(s.min) << " .. " << static_cast<long long>(s.max) << ")"; break;
        case T::real: os << "  (number " << s.min << " .. " << s.max << ")"; break;
        case T::choice: os << "  (" << s.choices << ")"; break;
        }
        os << "\n      " << s.help << "\n";
    }
    return os.str();
}

Status Settings::set(std::string_view key_in, std::string_view value_in, std::string_view origin) {
    std::string key = trim(key_in), value = trim(value_in);
    const SettingSpec* spec = find_setting(key);
    if (!spec)
        return Error::usage(str(origin, ": unknown setting '", key, "' (gridlight render --help-settings lists them)"));
    auto bad = [&](std::string_view why) {
        return Error::usage(str(origin, ": setting '", key, "' = '", value, "': ", why));
    };
    switch (spec->type) {
    case T::boolean: {
        bool b = false;
        if (!parse_bool(value, b)) return bad("expected on or off");
        values_[key] = b ? "on" : "off";
        break;
    }
    case T::integer: {
        long long i = 0;
        if (!parse_integer(value, i)) return bad("expected an integer");
        if (i < spec->min || i > spec->max)
            return bad(str("out of range [", static_cast<long long>(spec->min), ", ", static_cast<long long>(spec->max), "]"));
        values_[key] = std::to_string(i);
        break;
    }
    case T::real: {
        double d = 0;
        if (!parse_real(value, d)) return bad("expected a finite number");
        if (d < spec->min || d > spec->max) return bad(str("out of range [", spec->min, ", ", spec->max, "]"));
        values_[key] = value;
        break;
    }
    case T::choice: {
        std::string_view choices = spec->choices;
        bool found = false;
        size_t pos = 0;
        while (pos <= choices.size()) {
            size_t bar = choices.find('|', pos);
            if (bar == std::string_view::npos) bar = choices.size();
            if (choices.substr(pos, bar - pos) == value) found = true;
            pos = bar + 1;
        }
        if (!found) return bad(str("expected one of ", choices));
        values_[key] = value;
        break;
    }
    }
    return {};
}

Status Settings::set_assignment(std::string_view assignment, std::string_view origin) {
    size_t eq = assignment.find('=');
    if (eq == std::string_view::npos)
        return Error::usage(str(origin, ": expected key=value, got '", assignment, "'"));
    return set(assignment.substr(0, eq), assignment.substr(eq + 1), origin);
}

void Settings::merge(const Settings& other) {
    for (const auto& [k, v] : other.values_) values_[k] = v;
}

std::string Settings::text(std::string_view key) const {
    auto it = values_.find(std::string(key));
    if (it != values_.end()) return it->second;
    const SettingSpec* spec = find_setting(key);
    assert(spec && "setting not in the table");
    return spec ? std::string(spec->default_value) : std::string();
}

bool Settings::boolean(std::string_view key) const {
    bool b = false;
    parse_bool(text(key), b);
    return b;
}

long long Settings::integer(std::string_view key) const {
    long long i = 0;
    parse_integer(text(key), i);
    return i;
}

double Settings::real(std::string_view key) const {
    double d = 0;
    parse_real(text(key), d);
    return d;
}

std::string Settings::choice(std::string_view key) const { return text(key); }

std::map<std::string, std::string> Settings::effective_values() const {
    std::map<std::string, std::string> out;
    for (const SettingSpec& s : k_table) out[std::string(s.key)] = text(s.key);
    return out;
}

}  // namespace rt
