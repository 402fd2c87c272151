#include "runtime/scene/loader_json.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

namespace rt::loader {
namespace {

bool plain_key(std::string_view k) {
    if (k.empty()) return false;
    for (char c : k)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
    return true;
}

std::string describe_range(const Range& r) {
    const bool has_min = r.min > -1e299, has_max = r.max < 1e299;
    if (has_min && has_max) return str("in [", r.min, ", ", r.max, "]");
    if (has_min) return str(r.min_exclusive ? "> " : ">= ", r.min);
    if (has_max) return str("<= ", r.max);
    return "finite";
}

// Tracks where the parser is, to name duplicate keys by their path.
class DuplicateKeyFinder {
public:
    bool on_event(nlohmann::json::parse_event_t event, const Json& parsed) {
        using E = nlohmann::json::parse_event_t;
        switch (event) {
        case E::object_start: frames_.push_back(Frame{false}); break;
        case E::array_start: frames_.push_back(Frame{true}); break;
        case E::key: {
            Frame& top = frames_.back();
            top.key = parsed.get<std::string>();
            if (!top.seen.insert(top.key).second && duplicate_.empty()) duplicate_ = json_child(parent_path(), top.key);
            break;
        }
        case E::object_end:
        case E::array_end:
            frames_.pop_back();
            advance();
            break;
        case E::value: advance(); break;
        }
        return true;
    }
    const std::string& duplicate() const { return duplicate_; }

private:
    struct Frame {
        bool array = false;
        std::size_t index = 0;
        std::string key;
        std::set<std::string> seen;
    };
    void advance() {
        if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    }
    // The path of the innermost object (every frame but the last selects its child by key or index).
    std::string parent_path() const {
        std::string p;
        for (std::size_t i = 0; i + 1 < frames_.size(); ++i)
            p = frames_[i].array ? json_index(p, frames_[i].index) : json_child(p, frames_[i].key);
        return p;
    }
    std::vector<Frame> frames_;
    std::string duplicate_;
};

}  // namespace

std::string json_child(const std::string& path, std::string_view key) {
    if (plain_key(key)) return path.empty() ? std::string(key) : str(path, ".", key);
    return str(path, "[", Json(std::string(key)).dump(), "]");
}

std::string json_index(const std::string& path, std::size_t i) { return str(path, "[", i, "]"); }

std::string json_describe(const Json& v) {
    switch (v.type()) {
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return str("the boolean ", v.dump());
    case Json::value_t::string: return str("the string ", v.dump());
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return str("the number ", v.dump());
    case Json::value_t::array: return str("an array of ", v.size());
    case Json::value_t::object: return "an object";
    default: return "an unsupported value";
    }
}

Result<Json> parse_json_file(const std::string& file) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return Error{str(file, ": ", fs::exists(file, ec) ? "not a regular file" : "no such file")};
    std::ifstream in(file, std::ios::binary);
    if (!in) return Error{str(file, ": cannot open for reading")};
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string text = ss.str();
    DuplicateKeyFinder dup;
    try {
        Json j = Json::parse(
            text, [&](int, nlohmann::json::parse_event_t e, Json& parsed) { return dup.on_event(e, parsed); }, true, false);
        if (!dup.duplicate().empty()) return Error{str(file, ": ", dup.duplicate(), ": the key appears twice in its object")};
        return j;
    } catch (const Json::parse_error& e) {
        // e.byte: 1-based index of the character where parsing failed.
        const std::size_t at = std::min<std::size_t>(e.byte > 0 ? e.byte - 1 : 0, text.size());
        std::size_t line = 1, column = 1;
        for (std::size_t i = 0; i < at; ++i) {
            if (text[i] == '\n') { ++line; column = 1; } else { ++column; }
        }
        std::string why = e.what();
        if (auto p = why.find("syntax error"); p != std::string::npos) why = why.substr(p);
        else if (auto q = why.find("] "); q != std::string::npos) why = why.substr(q + 2);
        const std::string near = text.substr(at >= 8 ? at - 8 : 0, 16);
        std::string hint;
        if (near.find("NaN") != std::string::npos || near.find("Infinity") != std::string::npos)
            hint = " (NaN and Infinity are not JSON numbers)";
        return Error{str(file, ":", line, ":", column, ": malformed JSON: ", why, hint)};
    } catch (const Json::exception& e) {
        std::string why = e.what();
        if (auto q = why.find("] "); q != std::string::npos) why = why.substr(q + 2);
        return Error{str(file, ": malformed JSON: ", why)};
    }
}

Error JsonReader::fail(const std::string& path, const std::string& reason) const {
    return path.empty() ? Error{str(file_, ": ", reason)} : Error{str(file_, ": ", path, ": ", reason)};
}

Status JsonReader::object(const Json& v, const std::string& path) const {
    if (!v.is_object()) return fail(path, str("expected an object, got ", json_describe(v)));
    return {};
}

Status JsonReader::array(const Json& v, const std::string& path) const {
    if (!v.is_array()) return fail(path, str("expected an array, got ", json_describe(v)));
    return {};
}

Status JsonReader::keys(const Json& obj, const std::string& path, std::initializer_list<std::string_view> allowed,
                        std::string_view what) const {
    for (auto it = obj.begin(); it != obj.end(); ++it) {
        bool known = false;
        for (std::string_view a : allowed) known = known || a == it.key();
        if (known) continue;
        std::string list;
        for (std::string_view a : allowed) list += str(list.empty() ? "" : ", ", a);
        return fail(json_child(path, it.key()), str("unknown key for ", what, " (known keys: ", list, ")"));
    }
    return {};
}

Result<double> JsonReader::number(const Json& v, const std::string& path, Range range) const {
    if (!v.is_number()) return fail(path, str("expected a number, got ", json_describe(v)));
    const double d = v.get<double>();
    if (!std::isfinite(d)) return fail(path, "the number is not finite");
    const bool low = range.min_exclusive ? !(d > range.min) : d < range.min;
    if (low || d > range.max) return fail(path, str("the value ", d, " is out of range: it must be ", describe_range(range)));
    return d;
}

Result<float> JsonReader::number_f(const Json& v, const std::string& path, Range range) const {
    GL_TRY_ASSIGN(const double d, number(v, path, range));
    if (!std::isfinite(static_cast<float>(d))) return fail(path, str("the value ", d, " does not fit a float"));
    return static_cast<float>(d);
}

Result<std::int64_t> JsonReader::integer(const Json& v, const std::string& path, std::int64_t min, std::int64_t max) const {
    if (!v.is_number()) return fail(path, str("expected an integer, got ", json_describe(v)));
    std::int64_t i;
    if (v.is_number_unsigned()) {
        const auto u = v.get<std::uint64_t>();
        if (u > static_cast<std::uint64_t>(max)) return fail(path, str("the value ", u, " is out of range [", min, ", ", max, "]"));
        i = static_cast<std::int64_t>(u);
    } else if (v.is_number_integer()) {
        i = v.get<std::int64_t>();
    } else {
        const double d = v.get<double>();
        if (!std::isfinite(d) || d != std::floor(d) || std::abs(d) > 9.0e15)
            return fail(path, str("expected an integer, got ", json_describe(v)));
        i = static_cast<std::int64_t>(d);
    }
    if (i < min || i > max) return fail(path, str("the value ", i, " is out of range [", min, ", ", max, "]"));
    return i;
}

Result<bool> JsonReader::boolean(const Json& v, const std::string& path) const {
    if (!v.is_boolean()) return fail(path, str("expected true or false, got ", json_describe(v)));
    return v.get<bool>();
}

Result<std::string> JsonReader::string(const Json& v, const std::string& path, bool allow_empty) const {
    if (!v.is_string()) return fail(path, str("expected a string, got ", json_describe(v)));
    std::string s = v.get<std::string>();
    if (s.empty() && !allow_empty) return fail(path, "the string is empty");
    return s;
}

Result<glm::dvec3> JsonReader::vec3(const Json& v, const std::string& path, Range range) const {
    if (!v.is_array() || v.size() != 3) return fail(path, str("expected [x, y, z], got ", json_describe(v)));
    glm::dvec3 out(0.0);
    for (int i = 0; i < 3; ++i) {
        GL_TRY_ASSIGN(out[i], number(v[i], json_index(path, i), range));
    }
    return out;
}

Result<glm::dvec3> JsonReader::rgb(const Json& v, const std::string& path, Range range) const {
    if (v.is_number()) {
        GL_TRY_ASSIGN(const double d, number(v, path, range));
        return glm::dvec3(d);
    }
    if (!v.is_array() || v.size() != 3) return fail(path, str("expected a number or [r, g, b], got ", json_describe(v)));
    glm::dvec3 out(0.0);
    for (int i = 0; i < 3; ++i) {
        GL_TRY_ASSIGN(out[i], number(v[i], json_index(path, i), range));
    }
    return out;
}

}  // namespace rt::loader
