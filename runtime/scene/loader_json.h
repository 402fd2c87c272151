// Typed, path-naming reads of JSON values for the scene-file loader: every error names the file, the
// JSON path of the field (`lights[2].intensity`) and the reason. Private to runtime/scene (it includes
// nlohmann/json.hpp).
#pragma once
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include <glm/vec3.hpp>

#include "runtime/error.h"

namespace rt::loader {

// Insertion-ordered, so files are read (and written) in the order they list things.
using Json = nlohmann::ordered_json;

// "a" + "b" -> "a.b"; "" + "b" -> "b"; keys that are not plain identifiers are quoted: a["Table/0"].
std::string json_child(const std::string& path, std::string_view key);
// "a" + 2 -> "a[2]".
std::string json_index(const std::string& path, std::size_t i);
// What a value is, for "expected X, got Y": `a string "abc"`, `the number 3`, `an array`, ...
std::string json_describe(const Json& v);

// Reads and parses a JSON file. Malformed JSON is reported with line and column; duplicate keys in an
// object are errors (one of the two values would be lost silently).
Result<Json> parse_json_file(const std::string& file);

// Number constraints.
struct Range {
    double min = -1e300, max = 1e300;
    bool min_exclusive = false;
    static Range non_negative() { return {0.0, 1e300, false}; }
    static Range positive() { return {0.0, 1e300, true}; }
    static Range between(double lo, double hi) { return {lo, hi, false}; }
};

class JsonReader {
public:
    explicit JsonReader(std::string file) : file_(std::move(file)) {}
    const std::string& file() const { return file_; }

    // "file: path: reason" (or "file: reason" at the top level).
    Error fail(const std::string& path, const std::string& reason) const;

    Status object(const Json& v, const std::string& path) const;
    Status array(const Json& v, const std::string& path) const;
    // Every key of `obj` must be one of `allowed`; `what` names the object in the message ("a point light").
    Status keys(const Json& obj, const std::string& path, std::initializer_list<std::string_view> allowed,
                std::string_view what) const;

    Result<double> number(const Json& v, const std::string& path, Range range = {}) const;
    Result<float> number_f(const Json& v, const std::string& path, Range range = {}) const;
    Result<std::int64_t> integer(const Json& v, const std::string& path, std::int64_t min, std::int64_t max) const;
    Result<bool> boolean(const Json& v, const std::string& path) const;
    Result<std::string> string(const Json& v, const std::string& path, bool allow_empty = false) const;
    // [x, y, z] of finite numbers, each within `range`.
    Result<glm::dvec3> vec3(const Json& v, const std::string& path, Range range = {}) const;
    // [r, g, b] or a scalar (-> r = g = b), each within `range`.
    Result<glm::dvec3> rgb(const Json& v, const std::string& path, Range range) const;

private:
    std::string file_;
};

}  // namespace rt::loader
