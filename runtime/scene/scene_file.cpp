// Loading JSON scene files (scene_file.h). Saving is in loader_scene_save.cpp.
#include "runtime/scene/scene_file.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <vector>

#include <glm/trigonometric.hpp>

#include "ecs/components/area_light.h"
#include "ecs/components/camera.h"
#include "ecs/components/directional_light.h"
#include "ecs/components/material.h"
#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/gltf_loader.h"
#include "runtime/scene/loader_base.h"
#include "runtime/scene/loader_json.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_limits.h"

namespace rt {
namespace {

namespace fs = std::filesystem;
using loader::Json;
using loader::json_child;
using loader::json_index;
using loader::Range;

// Positions (metres) and per-axis scales the renderer can represent (scene_limits.h).
const Range k_coordinate_range = Range::between(-k_max_coordinate, k_max_coordinate);

const Json* find(const Json& obj, std::string_view key) {
    auto it = obj.find(key);
    return it == obj.end() ? nullptr : &*it;
}

enum class LightKind { none, point, spot, directional, area };

const char* kind_name(LightKind k) {
    switch (k) {
    case LightKind::point: return "point";
    case LightKind::spot: return "spot";
    case LightKind::directional: return "directional";
    case LightKind::area: return "area";
    default: return "none";
    }
}

// The light components of one entity, edited as a unit.
struct LightState {
    LightKind kind = LightKind::none;
    ecs::PointLight point;
    ecs::SpotLight spot;
    ecs::DirectionalLight directional;
    ecs::AreaLight area;

    static LightState of(const ecs::Registry& r, ecs::Entity e) {
        LightState s;
        if (auto* p = r.try_get<ecs::PointLight>(e)) { s.kind = LightKind::point; s.point = *p; }
        else if (auto* p = r.try_get<ecs::SpotLight>(e)) { s.kind = LightKind::spot; s.spot = *p; }
        else if (auto* p = r.try_get<ecs::DirectionalLight>(e)) { s.kind = LightKind::directional; s.directional = *p; }
        else if (auto* p = r.try_get<ecs::AreaLight>(e)) { s.kind = LightKind::area; s.area = *p; }
        return s;
    }
    void store(ecs::Registry& r, ecs::Entity e) const {
        switch (kind) {
        case LightKind::point: r.emplace_or_replace<ecs::PointLight>(e, point); break;
        case LightKind::spot: r.emplace_or_replace<ecs::SpotLight>(e, spot); break;
        case LightKind::directional: r.emplace_or_replace<ecs::DirectionalLight>(e, directional); break;
        case LightKind::area: r.emplace_or_replace<ecs::AreaLight>(e, area); break;
        case LightKind::none: break;
        }
    }
};

constexpr std::string_view k_light_value_keys[] = {"intensity", "irradiance", "radiance", "color", "range", "radius",
                                                   "inner_cone_degrees", "outer_cone_degrees", "angular_radius_degrees",
                                                   "width", "height", "two_sided"};
constexpr std::string_view k_placement_keys[] = {"position", "rotation_euler_degrees", "direction", "look_at", "up", "scale"};

bool is_one_of(std::string_view key, std::span<const std::string_view> set) {
    for (std::string_view s : set)
        if (s == key) return true;
    return false;
}

class Loader {
public:
    Loader(std::string file) : in_(file), file_(std::move(file)) {}

    Result<Scene> run() {
        GL_TRY_ASSIGN(const Json root, loader::parse_json_file(file_));
        GL_TRY(in_.object(root, ""));
        GL_TRY(in_.keys(root, "",
                        {"version", "gltf", "builtin", "radiometric", "frame_seconds", "camera", "lights", "overrides",
                         "settings", "animation"},
                        "a scene file"));
        if (const Json* v = find(root, "version")) {
            GL_TRY_ASSIGN(const auto version, in_.integer(*v, "version", 0, 1 << 30));
            if (version != 1) return in_.fail("version", str("version ", version, " is not supported (this build reads version 1)"));
        }
        GL_TRY(load_base(root));
        if (const Json* v = find(root, "frame_seconds")) {
            GL_TRY_ASSIGN(scene_.frame_seconds, in_.number(*v, "frame_seconds", Range::positive()));
        }
        if (const Json* v = find(root, "lights")) GL_TRY(apply_lights(*v));
        if (const Json* v = find(root, "overrides")) GL_TRY(apply_overrides(*v));
        if (const Json* v = find(root, "camera")) GL_TRY(apply_camera(*v));
        if (const Json* v = find(root, "animation")) GL_TRY(apply_animation(*v));
        if (const Json* v = find(root, "settings")) GL_TRY(apply_settings(*v));
        scene_.name = file_;
        scene_.source.scene_file = file_;
        return std::move(scene_);
    }

private:
    Status load_base(const Json& root) {
        const Json* gltf = find(root, "gltf");
        const Json* builtin = find(root, "builtin");
        if (gltf && builtin) return in_.fail("", "give either \"gltf\" or \"builtin\", not both");
        if (!gltf && !builtin) return in_.fail("", "missing required field \"gltf\" or \"builtin\" (the base scene)");
        const Json* radiometric = find(root, "radiometric");
        if (radiometric && !gltf) return in_.fail("radiometric", "only applies to a \"gltf\" scene");
        if (gltf) {
            GL_TRY_ASSIGN(const std::string ref, in_.string(*gltf, "gltf"));
            GltfOptions options;
            if (radiometric) {
                GL_TRY_ASSIGN(options.radiometric, in_.boolean(*radiometric, "radiometric"));
            }
            fs::path p(ref);
            if (p.is_relative()) p = fs::path(file_).parent_path() / p;
            const std::string resolved = p.lexically_normal().string();
            auto loaded = load_gltf(resolved, options);
            if (!loaded) return in_.fail("gltf", loaded.error().message);
            scene_ = std::move(loaded).value();
            scene_.source.reference = ref;
            scene_.source.resolved_path = resolved;
        } else {
            GL_TRY_ASSIGN(const std::string name, in_.string(*builtin, "builtin"));
            auto made = load_builtin_scene(name);
            if (!made) return in_.fail("builtin", made.error().message);
            scene_ = std::move(made).value();
        }
        for (ecs::Entity e : scene_.registry.view<Name>()) used_.insert(scene_.registry.get<Name>(e).value);
        return {};
    }

    // Entities named `key`, or else every entity named "key/...".
    std::vector<ecs::Entity> targets(const std::string& key) {
        std::vector<ecs::Entity> exact, group;
        const std::string prefix = key + "/";
        for (auto [e, n] : scene_.registry.view<Name>().each()) {
            if (n.value == key) exact.push_back(e);
            else if (n.value.compare(0, prefix.size(), prefix) == 0) group.push_back(e);
        }
        auto by_index = [](ecs::Entity a, ecs::Entity b) { return ecs::to_index(a) < ecs::to_index(b); };
        std::sort(exact.begin(), exact.end(), by_index);
        std::sort(group.begin(), group.end(), by_index);
        return exact.empty() ? group : exact;
    }

    // position / orientation / scale keys of `o` applied to `t`.
    Status read_placement(const Json& o, const std::string& path, ecs::Transform& t, bool need_orientation) {
        if (const Json* v = find(o, "position")) {
            GL_TRY_ASSIGN(const glm::dvec3 p, in_.vec3(*v, json_child(path, "position"), k_coordinate_range));
            t.position = glm::vec3(p);
        }
        const Json* euler = find(o, "rotation_euler_degrees");
        const Json* dir = find(o, "direction");
        const Json* look = find(o, "look_at");
        const Json* up = find(o, "up");
        const int given = (euler ? 1 : 0) + (dir ? 1 : 0) + (look ? 1 : 0);
        if (given > 1) return in_.fail(path, "give only one of rotation_euler_degrees, direction, look_at");
        if (given == 0 && need_orientation)
            return in_.fail(path, "missing required field \"direction\" (or \"look_at\" or \"rotation_euler_degrees\")");
        if (up && !dir && !look) return in_.fail(json_child(path, "up"), "needs \"direction\" or \"look_at\"");
        glm::dvec3 up_v(0.0, 1.0, 0.0);
        if (up) {
            GL_TRY_ASSIGN(up_v, in_.vec3(*up, json_child(path, "up")));
            if (!(glm::length(up_v) > 0.0)) return in_.fail(json_child(path, "up"), "is a zero vector");
        }
        if (euler) {
            GL_TRY_ASSIGN(const glm::dvec3 a, in_.vec3(*euler, json_child(path, "rotation_euler_degrees")));
            t.rotation = loader::quat_from_euler_degrees(a);
        } else if (dir) {
            GL_TRY_ASSIGN(const glm::dvec3 d, in_.vec3(*dir, json_child(path, "direction")));
            if (!(glm::length(d) > 0.0)) return in_.fail(json_child(path, "direction"), "is a zero vector");
            t.rotation = loader::look_rotation(d, up_v);
        } else if (look) {
            GL_TRY_ASSIGN(const glm::dvec3 target, in_.vec3(*look, json_child(path, "look_at"), k_coordinate_range));
            const glm::dvec3 d = target - glm::dvec3(t.position);
            if (!(glm::length(d) > 1e-9)) return in_.fail(json_child(path, "look_at"), "equals the position");
            t.rotation = loader::look_rotation(d, up_v);
        }
        if (const Json* v = find(o, "scale")) {
            GL_TRY_ASSIGN(const glm::dvec3 s, in_.rgb(*v, json_child(path, "scale"), Range::between(-k_max_scale, k_max_scale)));
            if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) return in_.fail(json_child(path, "scale"), "a scale component is zero");
            for (int i = 0; i < 3; ++i)
                if (std::abs(s[i]) < k_min_scale)
                    return in_.fail(json_child(path, "scale"), str("the scale component ", s[i], " is too small: |scale| must be >= ", k_min_scale));
            t.scale = glm::vec3(s);
        }
        return {};
    }

    // The light keys of `o` applied to `s` (whose kind is set). Keys of other light kinds are errors.
    Status read_light_values(const Json& o, const std::string& path, LightState& s) {
        const LightKind k = s.kind;
        const char* quantity = k == LightKind::directional ? "irradiance" : (k == LightKind::area ? "radiance" : "intensity");
        const char* unit = k == LightKind::directional ? "W/m²" : (k == LightKind::area ? "W/(m²·sr)" : "W/sr");
        auto not_for = [&](std::string_view key) {
            return in_.fail(json_child(path, key), str("not a property of a ", kind_name(k), " light"));
        };
        for (std::string_view q : {"intensity", "irradiance", "radiance"})
            if (find(o, q) && q != quantity)
                return in_.fail(json_child(path, q), str("a ", kind_name(k), " light takes \"", quantity, "\" (", unit, ")"));
        const Json* value = find(o, quantity);
        const Json* color = find(o, "color");
        if (color && !value) return in_.fail(json_child(path, "color"), str("needs \"", quantity, "\" in the same object"));
        if (value) {
            GL_TRY_ASSIGN(glm::dvec3 v, in_.rgb(*value, json_child(path, quantity), Range::non_negative()));
            if (color) {
                GL_TRY_ASSIGN(const glm::dvec3 c, in_.rgb(*color, json_child(path, "color"), Range::non_negative()));
                v *= c;
            }
            if (!std::isfinite(float(v.x)) || !std::isfinite(float(v.y)) || !std::isfinite(float(v.z)))
                return in_.fail(json_child(path, quantity), color ? "the value times \"color\" is not finite as a float"
                                                                  : "the value is not finite as a float");
            const glm::vec3 f(v);
            switch (k) {
            case LightKind::point: s.point.intensity = f; break;
            case LightKind::spot: s.spot.intensity = f; break;
            case LightKind::directional: s.directional.irradiance = f; break;
            case LightKind::area: s.area.radiance = f; break;
            case LightKind::none: break;
            }
        }
        const bool pointlike = k == LightKind::point || k == LightKind::spot;
        for (std::string_view key : {"range", "radius"}) {
            const Json* v = find(o, key);
            if (!v) continue;
            if (!pointlike) return not_for(key);
            GL_TRY_ASSIGN(const float x, in_.number_f(*v, json_child(path, key), Range::non_negative()));
            float& dst = k == LightKind::point ? (key == "range" ? s.point.range : s.point.radius)
                                               : (key == "range" ? s.spot.range : s.spot.radius);
            dst = x;
        }
        for (std::string_view key : {"inner_cone_degrees", "outer_cone_degrees"}) {
            const Json* v = find(o, key);
            if (!v) continue;
            if (k != LightKind::spot) return not_for(key);
            GL_TRY_ASSIGN(const double deg, in_.number(*v, json_child(path, key), Range::between(0.0, 90.0)));
            (key == "inner_cone_degrees" ? s.spot.inner_cone : s.spot.outer_cone) = static_cast<float>(glm::radians(deg));
        }
        if (k == LightKind::spot && s.spot.inner_cone > s.spot.outer_cone) {
            const std::string at = find(o, "inner_cone_degrees") ? "inner_cone_degrees" : "outer_cone_degrees";
            return in_.fail(json_child(path, at), str("the inner cone (", glm::degrees(double(s.spot.inner_cone)),
                                                      "°) is wider than the outer cone (", glm::degrees(double(s.spot.outer_cone)), "°)"));
        }
        if (const Json* v = find(o, "angular_radius_degrees")) {
            if (k != LightKind::directional) return not_for("angular_radius_degrees");
            GL_TRY_ASSIGN(const double deg, in_.number(*v, json_child(path, "angular_radius_degrees"), Range{0.0, 90.0, false}));
            if (deg >= 90.0) return in_.fail(json_child(path, "angular_radius_degrees"), "must be below 90");
            s.directional.angular_radius = static_cast<float>(glm::radians(deg));
        }
        for (std::string_view key : {"width", "height"}) {
            const Json* v = find(o, key);
            if (!v) continue;
            if (k != LightKind::area) return not_for(key);
            GL_TRY_ASSIGN(const float x, in_.number_f(*v, json_child(path, key), Range::positive()));
            (key == "width" ? s.area.width : s.area.height) = x;
        }
        if (const Json* v = find(o, "two_sided")) {
            if (k != LightKind::area) return not_for("two_sided");
            GL_TRY_ASSIGN(s.area.two_sided, in_.boolean(*v, json_child(path, "two_sided")));
        }
        return {};
    }

    Result<ecs::VplEmitter> read_emitter(const Json& o, const std::string& path, ecs::VplEmitter e) {
        GL_TRY(in_.object(o, path));
        GL_TRY(in_.keys(o, path, {"paths", "max_bounces", "seed", "enabled"}, "a VPL emitter"));
        if (const Json* v = find(o, "paths")) {
            GL_TRY_ASSIGN(const auto n, in_.integer(*v, json_child(path, "paths"), 1, 0xFFFFFFFFll));
            e.path_budget = static_cast<uint32_t>(n);
        }
        if (const Json* v = find(o, "max_bounces")) {
            GL_TRY_ASSIGN(const auto n, in_.integer(*v, json_child(path, "max_bounces"), 1, k_max_vpl_bounces));
            e.max_bounces = static_cast<uint32_t>(n);
        }
        if (const Json* v = find(o, "seed")) {
            GL_TRY_ASSIGN(const auto n, in_.integer(*v, json_child(path, "seed"), 0, 0xFFFFFFFFll));
            e.seed = static_cast<uint32_t>(n);
        }
        if (const Json* v = find(o, "enabled")) {
            GL_TRY_ASSIGN(e.enabled, in_.boolean(*v, json_child(path, "enabled")));
        }
        e.light = ecs::null;
        return e;
    }

    Status check_new_name(const std::string& name, const std::string& path) {
        if (used_.count(name)) return in_.fail(path, str("the name '", name, "' is already used by another entity"));
        return {};
    }

    Status apply_lights(const Json& lights) {
        GL_TRY(in_.array(lights, "lights"));
        for (std::size_t i = 0; i < lights.size(); ++i) {
            const std::string path = json_index("lights", i);
            const Json& o = lights[i];
            GL_TRY(in_.object(o, path));
            const Json* type = find(o, "type");
            if (!type) return in_.fail(path, "missing required field \"type\" (point, spot, directional or area)");
            GL_TRY_ASSIGN(const std::string t, in_.string(*type, json_child(path, "type")));
            LightState s;
            if (t == "point") s.kind = LightKind::point;
            else if (t == "spot") s.kind = LightKind::spot;
            else if (t == "directional") s.kind = LightKind::directional;
            else if (t == "area") s.kind = LightKind::area;
            else return in_.fail(json_child(path, "type"), str("unknown light type '", t, "' (point, spot, directional or area)"));
            GL_TRY(in_.keys(o, path,
                            {"name", "type", "position", "direction", "look_at", "rotation_euler_degrees", "up", "scale", "intensity",
                             "irradiance", "radiance", "color", "range", "radius", "inner_cone_degrees", "outer_cone_degrees",
                             "angular_radius_degrees", "width", "height", "two_sided", "vpl_emitter"},
                            "a light"));
            const char* quantity = s.kind == LightKind::directional ? "irradiance" : (s.kind == LightKind::area ? "radiance" : "intensity");
            if (!find(o, quantity) && !find(o, "intensity") && !find(o, "irradiance") && !find(o, "radiance"))
                return in_.fail(path, str("missing required field \"", quantity, "\""));
            std::string name;
            if (const Json* n = find(o, "name")) {
                GL_TRY_ASSIGN(name, in_.string(*n, json_child(path, "name")));
                GL_TRY(check_new_name(name, json_child(path, "name")));
            } else {
                name = str("light", i);
                for (int k = 2; used_.count(name); ++k) name = str("light", i, "#", k);
            }
            ecs::Transform tf;
            GL_TRY(read_placement(o, path, tf, s.kind != LightKind::point));
            GL_TRY(read_light_values(o, path, s));
            std::optional<ecs::VplEmitter> emitter;
            if (const Json* v = find(o, "vpl_emitter")) {
                GL_TRY_ASSIGN(emitter, read_emitter(*v, json_child(path, "vpl_emitter"), {}));
            }
            ecs::Entity e = scene_.registry.create();
            scene_.registry.emplace<ecs::Transform>(e, tf);
            scene_.registry.emplace<Name>(e, Name{name});
            s.store(scene_.registry, e);
            if (emitter) scene_.registry.emplace<ecs::VplEmitter>(e, *emitter);
            used_.insert(name);
        }
        return {};
    }

    Status apply_override(const std::vector<ecs::Entity>& es, const Json& o, const std::string& path, const std::string& key,
                          std::vector<std::pair<ecs::Entity, std::string>>& renames) {
        ecs::Registry& r = scene_.registry;
        GL_TRY(in_.object(o, path));
        GL_TRY(in_.keys(o, path,
                        {"position", "rotation_euler_degrees", "direction", "look_at", "up", "scale", "albedo", "emission",
                         "intensity", "irradiance", "radiance", "color", "range", "radius", "inner_cone_degrees",
                         "outer_cone_degrees", "angular_radius_degrees", "width", "height", "two_sided", "fov_y_degrees",
                         "near", "far", "aspect", "vpl_emitter", "name", "removed"},
                        "an override"));
        if (const Json* v = find(o, "removed")) {
            GL_TRY_ASSIGN(const bool removed, in_.boolean(*v, json_child(path, "removed")));
            if (o.size() != 1) return in_.fail(json_child(path, "removed"), "cannot be combined with other keys");
            if (removed)
                for (ecs::Entity e : es) {
                    if (scene_.camera == e) scene_.camera = ecs::null;
                    r.destroy(e);
                }
            return {};
        }
        auto has_any = [&](std::span<const std::string_view> set) {
            for (auto it = o.begin(); it != o.end(); ++it)
                if (is_one_of(it.key(), set)) return std::string(it.key());
            return std::string();
        };
        // Each group of keys applies to the entities that have the matching component; a key that applies
        // to none of them is an error.
        auto none_have = [&](const std::string& k, const char* what) {
            return in_.fail(json_child(path, k), str(es.size() == 1 ? str("'", key, "' has no ") : str("no entity of '", key, "' has a "), what));
        };
        if (!has_any(k_placement_keys).empty()) {
            for (ecs::Entity e : es) {
                ecs::Transform t = r.contains<ecs::Transform>(e) ? r.get<ecs::Transform>(e) : ecs::Transform{};
                GL_TRY(read_placement(o, path, t, false));
                r.emplace_or_replace<ecs::Transform>(e, t);
            }
        }
        constexpr std::string_view material_keys[] = {"albedo", "emission"};
        if (const std::string k = has_any(material_keys); !k.empty()) {
            bool any = false;
            for (ecs::Entity e : es) {
                if (!r.contains<ecs::Material>(e)) continue;
                ecs::Material m = r.get<ecs::Material>(e);
                if (const Json* v = find(o, "albedo")) {
                    GL_TRY_ASSIGN(const glm::dvec3 a, in_.rgb(*v, json_child(path, "albedo"), Range::between(0.0, 1.0)));
                    m.albedo = glm::vec3(a);
                }
                if (const Json* v = find(o, "emission")) {
                    GL_TRY_ASSIGN(const glm::dvec3 a, in_.rgb(*v, json_child(path, "emission"), Range::non_negative()));
                    if (!std::isfinite(float(a.x)) || !std::isfinite(float(a.y)) || !std::isfinite(float(a.z)))
                        return in_.fail(json_child(path, "emission"), "the value is not finite as a float");
                    m.emission = glm::vec3(a);
                }
                r.replace<ecs::Material>(e, m);
                any = true;
            }
            if (!any) return none_have(k, "material");
        }
        if (const std::string k = has_any(k_light_value_keys); !k.empty()) {
            bool any = false;
            for (ecs::Entity e : es) {
                LightState s = LightState::of(r, e);
                if (s.kind == LightKind::none) continue;
                GL_TRY(read_light_values(o, path, s));
                s.store(r, e);
                any = true;
            }
            if (!any) return none_have(k, "light");
        }
        constexpr std::string_view camera_keys[] = {"fov_y_degrees", "near", "far", "aspect"};
        if (const std::string k = has_any(camera_keys); !k.empty()) {
            bool any = false;
            for (ecs::Entity e : es) {
                if (!r.contains<ecs::Camera>(e)) continue;
                ecs::Camera c = r.get<ecs::Camera>(e);
                GL_TRY(read_camera_values(o, path, c));
                r.replace<ecs::Camera>(e, c);
                any = true;
            }
            if (!any) return none_have(k, "camera");
        }
        if (const Json* v = find(o, "vpl_emitter")) {
            bool any = false;
            for (ecs::Entity e : es) {
                if (LightState::of(r, e).kind == LightKind::none) continue;
                any = true;
                if (v->is_null()) {
                    r.remove<ecs::VplEmitter>(e);
                    continue;
                }
                const ecs::VplEmitter* old = r.try_get<ecs::VplEmitter>(e);
                GL_TRY_ASSIGN(const ecs::VplEmitter em, read_emitter(*v, json_child(path, "vpl_emitter"), old ? *old : ecs::VplEmitter{}));
                r.emplace_or_replace<ecs::VplEmitter>(e, em);
            }
            if (!any) return none_have("vpl_emitter", "light");
        }
        if (const Json* v = find(o, "name")) {
            if (es.size() != 1) return in_.fail(json_child(path, "name"), str("'", key, "' names ", es.size(), " entities; rename them one by one"));
            GL_TRY_ASSIGN(const std::string n, in_.string(*v, json_child(path, "name")));
            renames.emplace_back(es[0], n);
        }
        return {};
    }

    Status apply_overrides(const Json& overrides) {
        GL_TRY(in_.object(overrides, "overrides"));
        std::vector<std::pair<ecs::Entity, std::string>> renames;
        std::vector<std::string> rename_paths;
        for (auto it = overrides.begin(); it != overrides.end(); ++it) {
            const std::string path = json_child("overrides", it.key());
            const std::vector<ecs::Entity> es = targets(it.key());
            if (es.empty()) return in_.fail(path, str("no entity is named '", it.key(), "'"));
            const std::size_t before = renames.size();
            GL_TRY(apply_override(es, it.value(), path, it.key(), renames));
            if (renames.size() > before) rename_paths.push_back(json_child(path, "name"));
        }
        for (const auto& [e, n] : renames) used_.erase(scene_.registry.get<Name>(e).value);
        for (std::size_t i = 0; i < renames.size(); ++i) {
            GL_TRY(check_new_name(renames[i].second, rename_paths[i]));
            used_.insert(renames[i].second);
            scene_.registry.replace<Name>(renames[i].first, Name{renames[i].second});
        }
        return {};
    }

    Status read_camera_values(const Json& o, const std::string& path, ecs::Camera& c) {
        if (const Json* v = find(o, "fov_y_degrees")) {
            GL_TRY_ASSIGN(const double deg, in_.number(*v, json_child(path, "fov_y_degrees"), Range{0.0, 180.0, true}));
            if (deg >= 180.0) return in_.fail(json_child(path, "fov_y_degrees"), "must be below 180");
            c.fov_y = static_cast<float>(glm::radians(deg));
        }
        if (const Json* v = find(o, "near")) {
            GL_TRY_ASSIGN(c.z_near, in_.number_f(*v, json_child(path, "near"), Range::positive()));
        }
        if (const Json* v = find(o, "far")) {
            GL_TRY_ASSIGN(c.z_far, in_.number_f(*v, json_child(path, "far"), Range::positive()));
        }
        if (const Json* v = find(o, "aspect")) {
            GL_TRY_ASSIGN(c.aspect, in_.number_f(*v, json_child(path, "aspect"), Range::non_negative()));
        }
        if (!(c.z_far > c.z_near))
            return in_.fail(json_child(path, find(o, "far") ? "far" : "near"),
                            str("far (", c.z_far, ") must be greater than near (", c.z_near, ")"));
        if (c.z_near < static_cast<float>(k_min_camera_near))
            return in_.fail(json_child(path, "near"), str("the value ", c.z_near, " is too small: near must be >= ", k_min_camera_near));
        if (double(c.z_far) > double(c.z_near) * k_max_camera_far_over_near * (1.0 + 1e-6))  // float rounding of both
            return in_.fail(json_child(path, find(o, "far") ? "far" : "near"),
                            str("far / near = ", double(c.z_far) / double(c.z_near), " is over ", k_max_camera_far_over_near,
                                " (depth precision)"));
        return {};
    }

    Status apply_camera(const Json& o) {
        const std::string path = "camera";
        GL_TRY(in_.object(o, path));
        GL_TRY(in_.keys(o, path,
                        {"name", "position", "look_at", "direction", "rotation_euler_degrees", "up", "fov_y_degrees", "near", "far",
                         "aspect"},
                        "the camera"));
        ecs::Registry& r = scene_.registry;
        ecs::Entity e = scene_.camera;
        std::string new_name = "camera";
        if (const Json* v = find(o, "name")) {
            GL_TRY_ASSIGN(new_name, in_.string(*v, json_child(path, "name")));
            const std::vector<ecs::Entity> named = targets(new_name);
            e = ecs::null;
            for (ecs::Entity n : named)
                if (r.get<Name>(n).value == new_name) e = n;
            if (e != ecs::null && !r.contains<ecs::Camera>(e))
                return in_.fail(json_child(path, "name"), str("the entity '", new_name, "' is not a camera"));
        }
        if (e == ecs::null) {
            GL_TRY(check_new_name(new_name, json_child(path, "name")));
            e = r.create();
            r.emplace<ecs::Transform>(e);
            r.emplace<ecs::Camera>(e);
            r.emplace<Name>(e, Name{new_name});
            used_.insert(new_name);
        }
        ecs::Transform t = r.contains<ecs::Transform>(e) ? r.get<ecs::Transform>(e) : ecs::Transform{};
        GL_TRY(read_placement(o, path, t, false));
        t.scale = glm::vec3(1.0f);
        r.emplace_or_replace<ecs::Transform>(e, t);
        ecs::Camera c = r.get<ecs::Camera>(e);
        GL_TRY(read_camera_values(o, path, c));
        r.replace<ecs::Camera>(e, c);
        scene_.camera = e;
        return {};
    }

    Status apply_animation(const Json& anims) {
        GL_TRY(in_.array(anims, "animation"));
        ecs::Registry& r = scene_.registry;
        for (std::size_t i = 0; i < anims.size(); ++i) {
            const std::string path = json_index("animation", i);
            const Json& a = anims[i];
            GL_TRY(in_.object(a, path));
            GL_TRY(in_.keys(a, path, {"target", "loop", "keys"}, "an animation track"));
            const Json* target = find(a, "target");
            if (!target) return in_.fail(path, "missing required field \"target\"");
            GL_TRY_ASSIGN(const std::string name, in_.string(*target, json_child(path, "target")));
            std::vector<ecs::Entity> es = targets(name);
            if (es.empty() && name == "camera" && scene_.camera != ecs::null) es = {scene_.camera};
            if (es.empty()) return in_.fail(json_child(path, "target"), str("no entity is named '", name, "'"));
            bool loop = true;
            if (const Json* v = find(a, "loop")) {
                GL_TRY_ASSIGN(loop, in_.boolean(*v, json_child(path, "loop")));
            }
            const Json* keys = find(a, "keys");
            if (!keys) return in_.fail(path, "missing required field \"keys\"");
            const std::string kpath = json_child(path, "keys");
            GL_TRY(in_.array(*keys, kpath));
            for (ecs::Entity e : es) {
                if (keys->empty()) {
                    r.remove<KeyframeTrack>(e);
                    continue;
                }
                const ecs::Transform base = r.contains<ecs::Transform>(e) ? r.get<ecs::Transform>(e) : ecs::Transform{};
                KeyframeTrack track;
                track.loop = loop;
                for (std::size_t k = 0; k < keys->size(); ++k) {
                    const std::string p = json_index(kpath, k);
                    const Json& key = (*keys)[k];
                    GL_TRY(in_.object(key, p));
                    GL_TRY(in_.keys(key, p, {"t", "position", "rotation_euler_degrees", "scale"}, "a key"));
                    const Json* t = find(key, "t");
                    if (!t) return in_.fail(p, "missing required field \"t\" (seconds)");
                    Keyframe f;
                    GL_TRY_ASSIGN(f.time, in_.number(*t, json_child(p, "t")));
                    if (k > 0 && !(f.time > track.keys.back().time))
                        return in_.fail(json_child(p, "t"), str("time ", f.time, " is not after the previous key's ", track.keys.back().time));
                    ecs::Transform tf = base;
                    GL_TRY(read_placement(key, p, tf, false));
                    f.position = tf.position;
                    f.rotation = tf.rotation;
                    f.scale = tf.scale;
                    track.keys.push_back(f);
                }
                r.emplace_or_replace<KeyframeTrack>(e, std::move(track));
            }
        }
        return {};
    }

    Status apply_settings(const Json& settings) {
        GL_TRY(in_.object(settings, "settings"));
        for (auto it = settings.begin(); it != settings.end(); ++it) {
            const std::string path = json_child("settings", it.key());
            const Json& v = it.value();
            std::string text;
            if (v.is_boolean()) text = v.get<bool>() ? "on" : "off";
            else if (v.is_number_integer() || v.is_number_unsigned()) text = v.dump();
            else if (v.is_number_float()) text = v.dump();
            else if (v.is_string()) text = v.get<std::string>();
            else return in_.fail(path, str("expected a string, number or boolean, got ", loader::json_describe(v)));
            Status s = scene_.settings.set(it.key(), text, str(file_, ": ", path));
            if (!s) return Error{std::move(s).error().message};  // a failure of the file, not a usage error
        }
        return {};
    }

    loader::JsonReader in_;
    std::string file_;
    Scene scene_;
    std::set<std::string> used_;
};

std::string lowercase_extension(const std::string& path) {
    std::string ext = fs::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return ext;
}

}  // namespace

Result<Scene> load_scene_file(const std::string& path) { return Loader(path).run(); }

Result<Scene> load_builtin_scene(const std::string& name, const Settings& overrides) {
    GL_TRY_ASSIGN(Scene scene, make_builtin_scene(name, overrides));
    scene.source.kind = SceneSource::Kind::builtin;
    scene.source.reference = name;
    scene.source.base = loader::capture_base(scene);
    return scene;
}

Result<Scene> load_scene(const std::string& spec, const Settings& overrides) {
    for (const std::string& n : builtin_scene_names())
        if (n == spec) return load_builtin_scene(spec, overrides);
    const std::string ext = lowercase_extension(spec);
    if (ext == ".json") return load_scene_file(spec);
    if (ext == ".gltf" || ext == ".glb") return load_gltf(spec);
    std::string names;
    for (const std::string& n : builtin_scene_names()) names += (names.empty() ? "" : ", ") + n;
    return Error{str("unknown scene '", spec, "': not a built-in scene (", names, ") nor a .json, .gltf or .glb file")};
}

}  // namespace rt
