// validate_mesh and drop_degenerate_triangles (scene.h): the checks every mesh passes on its way into a
// Scene, whatever produced it (glTF, built-in scenes, tests).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include <glm/geometric.hpp>

#include "runtime/scene/scene.h"
#include "runtime/scene/scene_limits.h"

namespace rt {
namespace {

// A triangle is degenerate (zero area) when two of its indices are equal or when twice its area is
// negligible against its longest edge squared (collinear or coincident corners). The test is done in
// double so that float rounding of the corners does not decide it.
bool is_degenerate(const MeshData& mesh, const glm::uvec3& t) {
    if (t.x == t.y || t.y == t.z || t.x == t.z) return true;
    const glm::dvec3 a(mesh.positions[t.x]), b(mesh.positions[t.y]), c(mesh.positions[t.z]);
    const glm::dvec3 ab = b - a, ac = c - a, bc = c - b;
    const double longest2 = std::max({glm::dot(ab, ab), glm::dot(ac, ac), glm::dot(bc, bc)});
    if (!(longest2 > 0.0)) return true;
    const double twice_area = glm::length(glm::cross(ab, ac));
    return twice_area <= 1e-12 * longest2;
}

bool in_range(const MeshData& mesh, const glm::uvec3& t) {
    const std::size_t n = mesh.positions.size();
    return t.x < n && t.y < n && t.z < n;
}

template <class V>
std::string format_vec(const V& v) {
    std::string s = "(";
    for (int i = 0; i < V::length(); ++i) s += str(i ? ", " : "", v[i]);
    return s + ")";
}

template <class V>
bool finite(const V& v) {
    for (int i = 0; i < V::length(); ++i)
        if (!std::isfinite(v[i])) return false;
    return true;
}

}  // namespace

uint32_t drop_degenerate_triangles(MeshData& mesh) {
    std::size_t kept = 0;
    for (const glm::uvec3& t : mesh.triangles) {
        // Triangles with an index out of range are dropped too (validate_mesh reports them as errors).
        if (in_range(mesh, t) && !is_degenerate(mesh, t)) mesh.triangles[kept++] = t;
    }
    const auto dropped = static_cast<uint32_t>(mesh.triangles.size() - kept);
    mesh.triangles.resize(kept);
    return dropped;
}

Status validate_mesh(const MeshData& mesh, const std::string& where) {
    const std::size_t n = mesh.positions.size();
    if (!mesh.normals.empty() && mesh.normals.size() != n)
        return Error{str(where, ": ", mesh.normals.size(), " normals for ", n, " vertices")};
    if (!mesh.uvs.empty() && mesh.uvs.size() != n)
        return Error{str(where, ": ", mesh.uvs.size(), " texture coordinates for ", n, " vertices")};
    for (std::size_t i = 0; i < n; ++i) {
        if (!finite(mesh.positions[i]))
            return Error{str(where, ": vertex ", i, " has a non-finite position ", format_vec(mesh.positions[i]))};
        for (int c = 0; c < 3; ++c)
            if (std::abs(double(mesh.positions[i][c])) > k_max_coordinate)
                return Error{str(where, ": vertex ", i, " position ", format_vec(mesh.positions[i]),
                                 " is out of range: each coordinate must be within +-", k_max_coordinate, " m")};
        if (!mesh.normals.empty() && !finite(mesh.normals[i]))
            return Error{str(where, ": vertex ", i, " has a non-finite normal ", format_vec(mesh.normals[i]))};
        if (!mesh.uvs.empty() && !finite(mesh.uvs[i]))
            return Error{str(where, ": vertex ", i, " has non-finite texture coordinates ", format_vec(mesh.uvs[i]))};
    }
    if (mesh.triangles.empty()) return Error{str(where, ": the mesh has no triangles")};
    std::size_t valid = 0;
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const glm::uvec3& t = mesh.triangles[i];
        if (!in_range(mesh, t))
            return Error{str(where, ": triangle ", i, " has vertex index ", std::max({t.x, t.y, t.z}),
                             " out of range (the mesh has ", n, " vertices)")};
        if (!is_degenerate(mesh, t)) ++valid;
    }
    if (valid == 0)
        return Error{str(where, ": the mesh has no non-degenerate triangle (all ", mesh.triangles.size(),
                         " triangles have zero area)")};
    return {};
}

}  // namespace rt
