// glTF 2.0 -> Scene (gltf_loader.h): hierarchy, materials, cameras, KHR_lights_punctual.
#include "runtime/scene/gltf_loader.h"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <utility>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>

#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "runtime/log.h"
#include "runtime/scene/loader_base.h"
#include "runtime/scene/loader_gltf.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_limits.h"

namespace rt {
namespace {

using loader::GltfFile;

constexpr double k_pi = 3.14159265358979323846;

// Extensions a file may require: the two this loader reads, and two that only change specular reflection,
// which a Lambertian material does not have. Any other required extension is an error.
const std::set<std::string> k_supported_extensions = {"KHR_lights_punctual", "KHR_materials_emissive_strength",
                                                      "KHR_materials_ior", "KHR_materials_specular"};

std::string quoted_name(const std::string& kind, int index, const std::string& name) {
    return name.empty() ? str(kind, " ", index) : str(kind, " ", index, " '", name, "'");
}

bool finite_vec(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}

// A float that stays finite (a double in range of the file may overflow a float).
bool finite_float(double x) { return std::isfinite(x) && std::isfinite(static_cast<float>(x)); }

// A KHR_lights_punctual light, checked and converted.
struct LightDesc {
    enum class Type { point, spot, directional } type = Type::point;
    glm::vec3 value{0.0f};  // W/sr (point, spot) or W/m² (directional)
    float range = 0.0f, inner = 0.0f, outer = 0.0f;
};

Result<LightDesc> convert_light(const GltfFile& f, int index, const GltfOptions& options) {
    const tinygltf::Light& l = f.model.lights[index];
    const std::string where = str(f.path, ": light ", index, l.name.empty() ? "" : str(" '", l.name, "'"));
    LightDesc d;
    if (l.type == "point") d.type = LightDesc::Type::point;
    else if (l.type == "spot") d.type = LightDesc::Type::spot;
    else if (l.type == "directional") d.type = LightDesc::Type::directional;
    else return Error{str(where, ": unknown light type '", l.type, "' (KHR_lights_punctual has point, spot, directional)")};
    if (!std::isfinite(l.intensity)) return Error{str(where, ": intensity is not a finite number")};
    if (l.intensity < 0.0) return Error{str(where, ": intensity ", l.intensity, " is negative")};
    glm::dvec3 color(1.0);
    if (!l.color.empty()) {
        if (l.color.size() != 3) return Error{str(where, ": color has ", l.color.size(), " components, not 3")};
        if (!finite_vec(l.color)) return Error{str(where, ": color is not finite")};
        color = glm::dvec3(l.color[0], l.color[1], l.color[2]);
        if (color.r < 0 || color.g < 0 || color.b < 0)
            return Error{str(where, ": color (", color.r, ", ", color.g, ", ", color.b, ") is negative")};
    }
    const double scale = options.radiometric ? 1.0 : 1.0 / k_lumens_per_watt;
    const glm::dvec3 value = color * l.intensity * scale;
    if (!finite_float(value.r) || !finite_float(value.g) || !finite_float(value.b))
        return Error{str(where, ": intensity ", l.intensity, " is out of range (not finite as a float)")};
    d.value = glm::vec3(value);
    if (!std::isfinite(l.range) || l.range < 0.0) return Error{str(where, ": range ", l.range, " is negative or not finite")};
    d.range = static_cast<float>(l.range);
    if (d.type == LightDesc::Type::spot) {
        const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
        if (!std::isfinite(inner) || !std::isfinite(outer) || inner < 0.0 || outer > 0.5 * k_pi + 1e-9 || inner > outer)
            return Error{str(where, ": spot cone angles inner ", inner, ", outer ", outer,
                             " must satisfy 0 <= innerConeAngle <= outerConeAngle <= pi/2")};
        d.inner = static_cast<float>(inner);
        d.outer = static_cast<float>(outer);
    }
    return d;
}

struct MaterialDesc {
    ecs::Material material;
    int texture = -1;  // glTF texture index of baseColorTexture
    int uv_set = 0;
};

Result<MaterialDesc> convert_material(const GltfFile& f, int index) {
    const tinygltf::Material& m = f.model.materials[index];
    const std::string where = str(f.path, ": ", quoted_name("material", index, m.name));
    MaterialDesc d;
    d.material.material_id = static_cast<uint32_t>(index) + 1;
    const std::vector<double>& bc = m.pbrMetallicRoughness.baseColorFactor;
    if (bc.size() != 4) return Error{str(where, ": baseColorFactor has ", bc.size(), " components, not 4")};
    if (!finite_vec(bc)) return Error{str(where, ": baseColorFactor is not finite")};
    for (int c = 0; c < 3; ++c)
        if (bc[c] < 0.0 || bc[c] > 1.0)
            return Error{str(where, ": baseColorFactor (", bc[0], ", ", bc[1], ", ", bc[2], ") is outside [0, 1]")};
    d.material.albedo = glm::vec3(bc[0], bc[1], bc[2]);
    d.texture = m.pbrMetallicRoughness.baseColorTexture.index;
    d.uv_set = m.pbrMetallicRoughness.baseColorTexture.texCoord;
    const std::vector<double>& em = m.emissiveFactor;
    if (em.size() != 3) return Error{str(where, ": emissiveFactor has ", em.size(), " components, not 3")};
    if (!finite_vec(em)) return Error{str(where, ": emissiveFactor is not finite")};
    if (em[0] < 0.0 || em[1] < 0.0 || em[2] < 0.0)
        return Error{str(where, ": emissiveFactor (", em[0], ", ", em[1], ", ", em[2], ") is negative")};
    double strength = 1.0;
    if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end()) {
        const tinygltf::Value& ext = it->second;
        if (ext.IsObject() && ext.Has("emissiveStrength")) {
            const tinygltf::Value& s = ext.Get("emissiveStrength");
            if (!s.IsNumber()) return Error{str(where, ": KHR_materials_emissive_strength.emissiveStrength is not a number")};
            strength = s.GetNumberAsDouble();
            if (!std::isfinite(strength) || strength < 0.0)
                return Error{str(where, ": emissiveStrength ", strength, " is negative or not finite")};
        }
    }
    const glm::dvec3 e = glm::dvec3(em[0], em[1], em[2]) * strength;
    if (!finite_float(e.r) || !finite_float(e.g) || !finite_float(e.b))
        return Error{str(where, ": emission is out of range (not finite as a float)")};
    d.material.emission = glm::vec3(e);
    return d;
}

Result<glm::dmat4> local_matrix(const GltfFile& f, int index) {
    const tinygltf::Node& n = f.model.nodes[index];
    const std::string where = str(f.path, ": ", quoted_name("node", index, n.name));
    if (!n.matrix.empty()) {
        if (n.matrix.size() != 16) return Error{str(where, ": matrix has ", n.matrix.size(), " elements, not 16")};
        glm::dmat4 m = glm::make_mat4(n.matrix.data());  // glTF matrices are column-major, as GLM's
        if (!loader::is_finite(m)) return Error{str(where, ": matrix is not finite")};
        if (m[0][3] != 0.0 || m[1][3] != 0.0 || m[2][3] != 0.0 || m[3][3] != 1.0)
            return Error{str(where, ": matrix is not affine (its last row is not 0 0 0 1)")};
        return m;
    }
    glm::dvec3 t(0.0), s(1.0);
    glm::dquat r(1.0, 0.0, 0.0, 0.0);
    if (!n.translation.empty()) {
        if (n.translation.size() != 3 || !finite_vec(n.translation)) return Error{str(where, ": translation is not 3 finite numbers")};
        t = glm::dvec3(n.translation[0], n.translation[1], n.translation[2]);
    }
    if (!n.rotation.empty()) {
        if (n.rotation.size() != 4 || !finite_vec(n.rotation)) return Error{str(where, ": rotation is not 4 finite numbers")};
        r = glm::dquat(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
        if (!(glm::length(r) > 0.0)) return Error{str(where, ": rotation is a zero quaternion")};
        r = glm::normalize(r);
    }
    if (!n.scale.empty()) {
        if (n.scale.size() != 3 || !finite_vec(n.scale)) return Error{str(where, ": scale is not 3 finite numbers")};
        s = glm::dvec3(n.scale[0], n.scale[1], n.scale[2]);
    }
    glm::dmat4 m = glm::mat4_cast(r);
    m[0] *= s.x;
    m[1] *= s.y;
    m[2] *= s.z;
    m[3] = glm::dvec4(t, 1.0);
    return m;
}

// A copy of `mesh` in world space: positions by m, normals by its inverse transpose, winding flipped for
// mirroring matrices so front faces stay front faces.
MeshData bake(const MeshData& mesh, const glm::dmat4& m) {
    MeshData out = mesh;
    const glm::dmat3 a(m);
    const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(a));
    for (glm::vec3& p : out.positions) p = glm::vec3(m * glm::dvec4(glm::dvec3(p), 1.0));
    for (glm::vec3& n : out.normals) {
        const glm::dvec3 v = normal_matrix * glm::dvec3(n);
        const double len = glm::length(v);
        n = len > 0.0 ? glm::vec3(v / len) : glm::vec3(0.0f, 0.0f, 1.0f);
    }
    if (glm::determinant(a) < 0.0)
        for (glm::uvec3& t : out.triangles) std::swap(t.y, t.z);
    return out;
}

class Importer {
public:
    Importer(const GltfFile& f, const GltfOptions& o, GltfReport& r) : f_(f), options_(o), report_(r) {}

    Result<Scene> run() {
        const tinygltf::Model& model = f_.model;
        // asset.version is "<major>.<minor>"; a loader reads the major version it was written for (glTF 3.1).
        if (const std::string& v = model.asset.version; v.rfind("2.", 0) != 0 && v != "2")
            return Error{str(f_.path, ": asset.version '", v, "' is not supported (this loader reads glTF 2.x)")};
        for (const std::string& ext : model.extensionsRequired)
            if (!k_supported_extensions.count(ext))
                return Error{str(f_.path, ": requires extension ", ext, ", which is not supported")};
        for (std::size_t i = 0; i < model.lights.size(); ++i) {
            GL_TRY_ASSIGN(LightDesc d, convert_light(f_, static_cast<int>(i), options_));
            lights_.push_back(d);
        }
        for (std::size_t i = 0; i < model.materials.size(); ++i) {
            GL_TRY_ASSIGN(MaterialDesc d, convert_material(f_, static_cast<int>(i)));
            materials_.push_back(d);
        }
        GL_TRY_ASSIGN(const std::vector<int> roots, root_nodes());
        scene_.name = f_.path;
        std::vector<bool> visited(model.nodes.size(), false);
        // Depth-first, children in file order.
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
        while (!stack.empty()) {
            auto [index, parent] = stack.back();
            stack.pop_back();
            const tinygltf::Node& node = model.nodes[index];
            if (visited[index])
                return Error{str(f_.path, ": ", quoted_name("node", index, node.name),
                                 " is reached twice in the hierarchy (a cycle or a node with two parents)")};
            visited[index] = true;
            ++report_.nodes;
            GL_TRY_ASSIGN(const glm::dmat4 local, local_matrix(f_, index));
            const glm::dmat4 world = parent * local;
            if (!loader::is_finite(world))
                return Error{str(f_.path, ": ", quoted_name("node", index, node.name), ": world matrix is not finite")};
            GL_TRY(add_node(index, world));
            for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) {
                if (*c < 0 || static_cast<std::size_t>(*c) >= model.nodes.size())
                    return Error{str(f_.path, ": ", quoted_name("node", index, node.name), ": child ", *c, " does not exist")};
                stack.emplace_back(*c, world);
            }
        }
        return std::move(scene_);
    }

private:
    Result<std::vector<int>> root_nodes() const {
        const tinygltf::Model& model = f_.model;
        int s = model.defaultScene >= 0 ? model.defaultScene : (model.scenes.empty() ? -1 : 0);
        std::vector<int> roots;
        if (s >= 0) {
            if (static_cast<std::size_t>(s) >= model.scenes.size())
                return Error{str(f_.path, ": default scene ", s, " does not exist")};
            for (int n : model.scenes[s].nodes) {
                if (n < 0 || static_cast<std::size_t>(n) >= model.nodes.size())
                    return Error{str(f_.path, ": scene ", s, " lists node ", n, ", which does not exist")};
                roots.push_back(n);
            }
            return roots;
        }
        std::vector<bool> is_child(model.nodes.size(), false);
        for (const tinygltf::Node& n : model.nodes)
            for (int c : n.children)
                if (c >= 0 && static_cast<std::size_t>(c) < model.nodes.size()) is_child[c] = true;
        for (std::size_t i = 0; i < model.nodes.size(); ++i)
            if (!is_child[i]) roots.push_back(static_cast<int>(i));
        return roots;
    }

    void warn(std::string message) {
        log_warn(message);
        report_.warnings.push_back(std::move(message));
    }

    std::string unique(const std::string& base) {
        std::string name = base;
        for (int k = 2; used_names_.count(name); ++k) name = str(base, "#", k);
        used_names_.insert(name);
        return name;
    }

    ecs::Entity make_entity(const std::string& name, const ecs::Transform& t) {
        ecs::Entity e = scene_.registry.create();
        scene_.registry.emplace<ecs::Transform>(e, t);
        scene_.registry.emplace<Name>(e, Name{name});
        used_names_.insert(name);
        return e;
    }

    Status add_node(int index, const glm::dmat4& world) {
        const tinygltf::Model& model = f_.model;
        const tinygltf::Node& node = model.nodes[index];
        const std::string where = str(f_.path, ": ", quoted_name("node", index, node.name));

        int light = -1;
        if (auto it = node.extensions.find("KHR_lights_punctual"); it != node.extensions.end() && it->second.IsObject() &&
                                                                   it->second.Has("light")) {
            const tinygltf::Value& v = it->second.Get("light");
            if (!v.IsNumber()) return Error{str(where, ": KHR_lights_punctual.light is not a number")};
            light = static_cast<int>(v.GetNumberAsInt());
            if (light < 0 || static_cast<std::size_t>(light) >= lights_.size())
                return Error{str(where, ": light ", light, " does not exist (the file has ", lights_.size(), " lights)")};
        }
        bool camera = false;
        if (node.camera >= 0) {
            if (static_cast<std::size_t>(node.camera) >= model.cameras.size())
                return Error{str(where, ": camera ", node.camera, " does not exist")};
            if (model.cameras[node.camera].type == "perspective") camera = true;
            else warn(str(where, ": camera ", node.camera, " of type '", model.cameras[node.camera].type, "' is skipped (only perspective cameras)"));
        }
        std::size_t primitives = 0;
        if (node.mesh >= 0) {
            if (static_cast<std::size_t>(node.mesh) >= model.meshes.size())
                return Error{str(where, ": mesh ", node.mesh, " does not exist")};
            primitives = model.meshes[node.mesh].primitives.size();
        }
        const std::size_t attachments = primitives + (camera ? 1 : 0) + (light >= 0 ? 1 : 0);
        if (attachments == 0) return {};
        GL_TRY(check_world_matrix(where, world, primitives > 0));
        const std::string base = unique(node.name.empty() ? str("node", index) : node.name);
        auto name_of = [&](const std::string& part) { return attachments == 1 ? base : unique(str(base, "/", part)); };

        const ecs::Transform rigid = loader::rigid_part(world);
        if (camera) GL_TRY(add_camera(node.camera, name_of("camera"), rigid));
        if (light >= 0) add_light(light, name_of("light"), rigid);
        if (primitives == 0) return {};

        const std::optional<ecs::Transform> trs = loader::decompose_trs(world);
        if (!trs) ++report_.baked_instances;
        for (std::size_t p = 0; p < primitives; ++p) {
            const std::string name = name_of(str(p));
            GL_TRY(add_primitive(node.mesh, static_cast<int>(p), name, trs, world));
        }
        return {};
    }

    // What the renderer can represent (scene_limits.h): a position within ±k_max_coordinate and, for meshes,
    // axes scaled by k_min_scale..k_max_scale (a zero scale is a singular instance transform).
    static Status check_world_matrix(const std::string& where, const glm::dmat4& world, bool has_mesh) {
        const glm::dvec3 t(world[3]);
        for (int i = 0; i < 3; ++i)
            if (std::abs(t[i]) > k_max_coordinate)
                return Error{str(where, ": world translation (", t.x, ", ", t.y, ", ", t.z, ") is out of range: each coordinate must be within +-",
                                 k_max_coordinate, " m")};
        if (!has_mesh) return {};
        for (int c = 0; c < 3; ++c) {
            const double len = glm::length(glm::dvec3(world[c]));
            if (!(len >= k_min_scale && len <= k_max_scale))
                return Error{str(where, ": world scale ", len, " along axis ", "xyz"[c], " is out of range: it must be in [",
                                 k_min_scale, ", ", k_max_scale, "]", len == 0.0 ? " (a zero scale is a singular transform)" : "")};
        }
        const double det = glm::determinant(glm::dmat3(world));
        if (!(std::abs(det) >= k_min_scale * k_min_scale * k_min_scale))
            return Error{str(where, ": world matrix is singular (determinant ", det, ")")};
        return {};
    }

    Status add_camera(int index, const std::string& name, const ecs::Transform& t) {
        const tinygltf::Camera& c = f_.model.cameras[index];
        const std::string where = str(f_.path, ": ", quoted_name("camera", index, c.name));
        const tinygltf::PerspectiveCamera& p = c.perspective;
        if (!std::isfinite(p.yfov) || p.yfov <= 0.0 || p.yfov >= k_pi)
            return Error{str(where, ": yfov ", p.yfov, " is not in (0, pi)")};
        if (!std::isfinite(p.znear) || p.znear <= 0.0) return Error{str(where, ": znear ", p.znear, " is not positive")};
        if (p.znear < k_min_camera_near) return Error{str(where, ": znear ", p.znear, " is too small: it must be >= ", k_min_camera_near)};
        if (!std::isfinite(p.zfar) || (p.zfar != 0.0 && p.zfar <= p.znear))
            return Error{str(where, ": zfar ", p.zfar, " is not greater than znear ", p.znear)};
        if (p.zfar > p.znear * k_max_camera_far_over_near * (1.0 + 1e-6))
            return Error{str(where, ": zfar / znear = ", p.zfar / p.znear, " is over ", k_max_camera_far_over_near, " (depth precision)")};
        if (!std::isfinite(p.aspectRatio) || p.aspectRatio < 0.0)
            return Error{str(where, ": aspectRatio ", p.aspectRatio, " is negative")};
        ecs::Camera cam;
        cam.fov_y = static_cast<float>(p.yfov);
        cam.z_near = static_cast<float>(p.znear);
        // zfar 0 means an infinite far plane; use the farthest plane the renderer's depth precision allows.
        cam.z_far = p.zfar > 0.0 ? static_cast<float>(p.zfar) : static_cast<float>(p.znear * k_max_camera_far_over_near);
        cam.aspect = static_cast<float>(p.aspectRatio);
        ecs::Entity e = make_entity(name, t);
        scene_.registry.emplace<ecs::Camera>(e, cam);
        if (scene_.camera == ecs::null) scene_.camera = e;
        ++report_.cameras;
        return {};
    }

    void add_light(int index, const std::string& name, const ecs::Transform& t) {
        const LightDesc& d = lights_[index];
        ecs::Entity e = make_entity(name, t);
        switch (d.type) {
        case LightDesc::Type::point: {
            ecs::PointLight l;
            l.intensity = d.value;
            l.range = d.range;
            scene_.registry.emplace<ecs::PointLight>(e, l);
            break;
        }
        case LightDesc::Type::spot: {
            ecs::SpotLight l;
            l.intensity = d.value;
            l.range = d.range;
            l.inner_cone = d.inner;
            l.outer_cone = d.outer;
            scene_.registry.emplace<ecs::SpotLight>(e, l);
            break;
        }
        case LightDesc::Type::directional: {
            ecs::DirectionalLight l;
            l.irradiance = d.value;
            scene_.registry.emplace<ecs::DirectionalLight>(e, l);
            break;
        }
        }
        ++report_.lights;
    }

    // The validated geometry of (mesh, primitive) for uv set `uv_set`, loaded once.
    Result<const MeshData*> primitive_mesh(int mesh, int prim, int uv_set) {
        const auto key = std::make_tuple(mesh, prim, uv_set);
        if (auto it = primitives_.find(key); it != primitives_.end()) return &it->second;
        const tinygltf::Mesh& m = f_.model.meshes[mesh];
        std::string where = str(f_.path, ": ", quoted_name("mesh", mesh, m.name));
        if (m.primitives.size() > 1) where += str(" primitive ", prim);
        std::vector<std::string> notes;
        GL_TRY_ASSIGN(MeshData data, loader::read_primitive(f_, m.primitives[prim], uv_set, where, notes));
        for (std::string& n : notes) warn(std::move(n));
        data.name = m.name.empty() ? str("mesh", mesh) : m.name;
        if (m.primitives.size() > 1) data.name += str("/", prim);
        GL_TRY(validate_mesh(data, where));
        if (const uint32_t dropped = drop_degenerate_triangles(data)) {
            report_.dropped_triangles += dropped;
            warn(str(where, ": dropped ", dropped, " zero-area triangle", dropped == 1 ? "" : "s", " of ",
                     data.triangles.size() + dropped));
        }
        return &primitives_.emplace(key, std::move(data)).first->second;
    }

    Result<uint32_t> texture_handle(int texture, const std::string& where) {
        if (auto it = textures_.find(texture); it != textures_.end()) return it->second;
        GL_TRY_ASSIGN(TextureData t, loader::decode_color_texture(f_, texture, where));
        const uint32_t h = scene_.assets.add_texture(std::move(t));
        ++report_.textures;
        textures_.emplace(texture, h);
        return h;
    }

    Status add_primitive(int mesh, int prim, const std::string& name, const std::optional<ecs::Transform>& trs,
                         const glm::dmat4& world) {
        const tinygltf::Primitive& p = f_.model.meshes[mesh].primitives[prim];
        ecs::Material material;
        int texture = -1, uv_set = 0;
        if (p.material >= 0) {
            if (static_cast<std::size_t>(p.material) >= materials_.size())
                return Error{str(f_.path, ": ", quoted_name("mesh", mesh, f_.model.meshes[mesh].name), " primitive ", prim,
                                 ": material ", p.material, " does not exist")};
            material = materials_[p.material].material;
            texture = materials_[p.material].texture;
            uv_set = materials_[p.material].uv_set;
        }
        GL_TRY_ASSIGN(const MeshData* data, primitive_mesh(mesh, prim, uv_set));
        if (texture >= 0) {
            const std::string where = str(f_.path, ": ", quoted_name("material", p.material, f_.model.materials[p.material].name),
                                          " baseColorTexture");
            if (data->uvs.empty()) {
                warn(str(where, ": mesh '", data->name, "' has no TEXCOORD_", uv_set, "; the texture is not used"));
            } else {
                GL_TRY_ASSIGN(material.albedo_texture, texture_handle(texture, where));
            }
        }
        uint32_t geometry;
        ecs::Transform t;
        if (trs) {
            t = *trs;
            const auto key = std::make_tuple(mesh, prim, uv_set);
            if (auto it = handles_.find(key); it != handles_.end()) {
                geometry = it->second;
            } else {
                geometry = scene_.assets.add_mesh(*data);
                handles_.emplace(key, geometry);
                ++report_.meshes;
            }
        } else {
            geometry = scene_.assets.add_mesh(bake(*data, world));
            ++report_.meshes;
        }
        ecs::Entity e = make_entity(name, t);
        scene_.registry.emplace<ecs::Mesh>(e, ecs::Mesh{geometry});
        scene_.registry.emplace<ecs::Material>(e, material);
        ++report_.mesh_entities;
        return {};
    }

    const GltfFile& f_;
    const GltfOptions& options_;
    GltfReport& report_;
    Scene scene_;
    std::vector<LightDesc> lights_;
    std::vector<MaterialDesc> materials_;
    std::map<std::tuple<int, int, int>, MeshData> primitives_;
    std::map<std::tuple<int, int, int>, uint32_t> handles_;
    std::map<int, uint32_t> textures_;
    std::set<std::string> used_names_;
};

std::string trimmed(std::string s) {
    if (s.rfind("[json.exception", 0) == 0)
        if (auto p = s.find("] "); p != std::string::npos) s = s.substr(p + 2);
    // tinygltf quotes a bad data URI in full (the whole buffer as base64): keep its start.
    for (std::size_t p = s.find("data:"); p != std::string::npos; p = s.find("data:", p + 1)) {
        std::size_t end = p;
        while (end < s.size() && s[end] != ' ' && s[end] != '\n') ++end;
        if (end - p > 48) s.replace(p + 40, end - p - 40, str("...(", end - p, " characters)"));
    }
    while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
    for (char& c : s)
        if (c == '\n') c = ';';
    return s;
}

}  // namespace

Result<Scene> load_gltf(const std::string& path, const GltfOptions& options, GltfReport* report) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return Error{str(path, ": ", fs::exists(path, ec) ? "not a regular file" : "no such file")};
    tinygltf::TinyGLTF ctx;
    tinygltf::Model model;
    std::string err, warn;
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (ext == ".glb") {
        // tinygltf does not check the GLB container version; version 1 is the old, incompatible KHR_binary_glTF.
        std::ifstream in(path, std::ios::binary);
        unsigned char header[8] = {};
        in.read(reinterpret_cast<char*>(header), sizeof header);
        if (in.gcount() == sizeof header && std::memcmp(header, "glTF", 4) == 0) {
            const uint32_t version = header[4] | header[5] << 8 | header[6] << 16 | uint32_t(header[7]) << 24;
            if (version != 2) return Error{str(path, ": GLB container version ", version, " is not supported (only 2)")};
        }
    }
    const bool ok = ext == ".glb" ? ctx.LoadBinaryFromFile(&model, &err, &warn, path)
                                  : ctx.LoadASCIIFromFile(&model, &err, &warn, path);
    if (!ok) return Error{str(path, ": cannot load glTF: ", err.empty() ? "unknown error" : trimmed(err))};
    if (!warn.empty()) log_debug(path, ": tinygltf: ", trimmed(warn));

    GltfReport local;
    GltfReport& r = report ? *report : local;
    r = GltfReport{};
    const GltfFile file{model, path, fs::path(path).parent_path().string()};
    Importer importer(file, options, r);
    GL_TRY_ASSIGN(Scene scene, importer.run());
    scene.source.kind = SceneSource::Kind::gltf;
    scene.source.reference = path;
    scene.source.resolved_path = path;
    scene.source.radiometric = options.radiometric;
    scene.source.base = loader::capture_base(scene);
    return scene;
}

}  // namespace rt
