// Saving JSON scene files (scene_file.h): the base reference, the camera, the lights the base does not
// have, overrides of base entities that changed, animation tracks and settings.
#include <charconv>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <unistd.h>

#include <glm/trigonometric.hpp>

#include "ecs/components/mesh.h"
#include "ecs/components/same.h"
#include "ecs/components/terrain.h"
#include "runtime/scene/loader_base.h"
#include "runtime/scene/loader_json.h"
#include "runtime/scene/loader_transform.h"
#include "runtime/scene/scene_file.h"

namespace rt {
namespace {

namespace fs = std::filesystem;
using loader::Json;

// The double whose shortest decimal form is the float's shortest decimal form: 0.1f is written as 0.1 and
// reads back as the same float.
double float_to_json(float x) {
    char buf[64];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, x);
    if (ec != std::errc()) return static_cast<double>(x);
    *end = '\0';
    return std::strtod(buf, nullptr);
}

// `x` rounded to `digits` significant decimal digits (-0 becomes 0).
double round_to(double x, int digits) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*g", digits, x);
    return std::strtod(buf, nullptr) + 0.0;
}

// Degrees for an angle stored as float radians: the shortest decimal that reads back as the same float,
// so 10° is written as 10 rather than 9.99999970909292.
double degrees_of(float radians) {
    const double exact = glm::degrees(static_cast<double>(radians));
    for (int digits = 1; digits <= 16; ++digits) {
        const double d = round_to(exact, digits);
        if (static_cast<float>(glm::radians(d)) == radians) return d;
    }
    return exact + 0.0;
}

// Euler angles of a float rotation, each rounded to the fewest digits that still read back as the same
// float quaternion (or full precision when no rounding does).
glm::dvec3 euler_of(const glm::quat& q) {
    const glm::dvec3 exact = loader::euler_degrees_from_quat(q);
    for (int digits = 1; digits <= 16; ++digits) {
        const glm::dvec3 d(round_to(exact.x, digits), round_to(exact.y, digits), round_to(exact.z, digits));
        const glm::quat back = loader::quat_from_euler_degrees(d);
        if (back == q || back == -q) return d;
    }
    return exact + glm::dvec3(0.0);
}

using ecs::same;
bool same(const KeyframeTrack& a, const KeyframeTrack& b) {
    if (a.loop != b.loop || a.keys.size() != b.keys.size()) return false;
    for (std::size_t i = 0; i < a.keys.size(); ++i) {
        const Keyframe &x = a.keys[i], &y = b.keys[i];
        if (x.time != y.time || x.position != y.position || x.rotation != y.rotation || x.scale != y.scale) return false;
    }
    return true;
}
template <class T>
bool same_optional(const T* now, const std::optional<T>& base) {
    if (!now || !base) return !now && !base;
    return same(*now, *base);
}

class Saver {
public:
    Saver(const Scene& s, const SceneFileInfo& info, std::string path) : s_(s), r_(s.registry), info_(info), path_(std::move(path)) {}

    Result<std::string> run() {
        const SceneSource& src = s_.source;
        if (src.kind == SceneSource::Kind::none)
            return fail("the scene has no source (it was not loaded from a glTF file, a built-in scene or a scene file)");
        if (!src.base) return fail("the scene has no snapshot of its base scene");
        base_ = src.base.get();
        Json root;
        root["version"] = 1;
        if (src.kind == SceneSource::Kind::gltf) {
            root["gltf"] = gltf_reference();
            if (src.radiometric) root["radiometric"] = true;
        } else {
            root["builtin"] = src.reference;
        }
        if (s_.frame_seconds != base_->frame_seconds) {
            if (!(std::isfinite(s_.frame_seconds) && s_.frame_seconds > 0)) return fail("frame_seconds is not a positive number");
            root["frame_seconds"] = s_.frame_seconds;
        }
        if (r_.valid(s_.camera)) root["camera"] = camera_section();
        Json lights = Json::array(), overrides = Json::object(), animation = Json::array();
        std::map<std::string, int> base_names;
        for (const BaseEntity& b : base_->entities)
            if (!b.name.empty()) ++base_names[b.name];
        for (const BaseEntity& b : base_->entities) {
            Json o = override_of(b);
            if (o.empty()) continue;
            if (b.name.empty()) return fail(str("entity #", ecs::to_index(b.entity), " of the base scene changed but has no name"));
            if (base_names[b.name] > 1) return fail(str("'", b.name, "' changed but ", base_names[b.name], " base entities have that name"));
            overrides[b.name] = std::move(o);
        }
        std::optional<Error> err;
        r_.each_entity([&](ecs::Entity e) {
            if (err) return;
            const BaseEntity* b = base_->find(e);
            if (!b) {
                if (r_.any_of<ecs::Mesh, ecs::Terrain>(e)) {
                    err = Error{str("cannot save ", path_, ": ", who(e), " has a mesh or terrain that is not part of the base scene")};
                    return;
                }
                if (r_.contains<ecs::Camera>(e) && e != s_.camera) {
                    err = Error{str("cannot save ", path_, ": ", who(e), " is a camera that is not part of the base scene and not the scene's camera")};
                    return;
                }
                if (kinds(e) > 0) lights.push_back(light_entry(e));
            }
            const KeyframeTrack* track = r_.try_get<KeyframeTrack>(e);
            const bool saved = b || kinds(e) > 0 || e == s_.camera;
            if (saved && !same_optional(track, b ? b->track : std::nullopt)) animation.push_back(track_entry(e, track));
        });
        if (err) return *err;
        if (!lights.empty()) root["lights"] = std::move(lights);
        if (!overrides.empty()) root["overrides"] = std::move(overrides);
        if (!animation.empty()) root["animation"] = std::move(animation);
        Json settings = Json::object();
        for (const auto& [key, text] : s_.settings.explicit_values()) settings[key] = setting_value(key, text);
        if (!settings.empty()) root["settings"] = std::move(settings);
        if (error_) return *error_;
        return root.dump(2) + "\n";
    }

private:
    Error fail(const std::string& why) const { return Error{str("cannot save ", path_, ": ", why)}; }

    std::string who(ecs::Entity e) const {
        if (const Name* n = r_.try_get<Name>(e)) return str("entity '", n->value, "'");
        return str("entity #", ecs::to_index(e));
    }

    void bad(ecs::Entity e, const std::string& what) {
        if (!error_) error_ = fail(str(who(e), ": ", what, " is not finite"));
    }
    Json num(float x, ecs::Entity e, const char* what) {
        if (!std::isfinite(x)) bad(e, what);
        return float_to_json(x);
    }
    Json vec(const glm::vec3& v, ecs::Entity e, const char* what) {
        if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) bad(e, what);
        return Json::array({float_to_json(v.x), float_to_json(v.y), float_to_json(v.z)});
    }
    Json degrees(float radians, ecs::Entity e, const char* what) {
        if (!std::isfinite(radians)) bad(e, what);
        return degrees_of(radians);
    }
    Json euler(const glm::quat& q, ecs::Entity e) {
        if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) bad(e, "rotation");
        const glm::dvec3 a = euler_of(q);
        return Json::array({a.x, a.y, a.z});
    }

    int kinds(ecs::Entity e) const {
        return int(r_.contains<ecs::PointLight>(e)) + int(r_.contains<ecs::SpotLight>(e)) +
               int(r_.contains<ecs::DirectionalLight>(e)) + int(r_.contains<ecs::AreaLight>(e));
    }

    std::string gltf_reference() const {
        const fs::path target = fs::absolute(s_.source.resolved_path).lexically_normal();
        if (info_.absolute_gltf_path) return target.string();
        const fs::path dir = fs::absolute(path_).lexically_normal().parent_path();
        const fs::path rel = target.lexically_relative(dir);
        return rel.empty() ? target.string() : rel.generic_string();
    }

    Json camera_section() {
        const ecs::Entity e = s_.camera;
        Json o;
        if (const Name* n = r_.try_get<Name>(e)) o["name"] = n->value;
        const ecs::Transform t = r_.contains<ecs::Transform>(e) ? r_.get<ecs::Transform>(e) : ecs::Transform{};
        o["position"] = vec(t.position, e, "position");
        o["rotation_euler_degrees"] = euler(t.rotation, e);
        const ecs::Camera c = r_.contains<ecs::Camera>(e) ? r_.get<ecs::Camera>(e) : ecs::Camera{};
        o["fov_y_degrees"] = degrees(c.fov_y, e, "fov_y");
        o["near"] = num(c.z_near, e, "near");
        o["far"] = num(c.z_far, e, "far");
        if (c.aspect != 0.0f) o["aspect"] = num(c.aspect, e, "aspect");
        return o;
    }

    void light_values(Json& o, ecs::Entity e) {
        if (const auto* l = r_.try_get<ecs::PointLight>(e)) {
            o["intensity"] = vec(l->intensity, e, "intensity");
            o["range"] = num(l->range, e, "range");
            o["radius"] = num(l->radius, e, "radius");
        } else if (const auto* l = r_.try_get<ecs::SpotLight>(e)) {
            o["intensity"] = vec(l->intensity, e, "intensity");
            o["range"] = num(l->range, e, "range");
            o["radius"] = num(l->radius, e, "radius");
            o["inner_cone_degrees"] = degrees(l->inner_cone, e, "inner_cone");
            o["outer_cone_degrees"] = degrees(l->outer_cone, e, "outer_cone");
        } else if (const auto* l = r_.try_get<ecs::DirectionalLight>(e)) {
            o["irradiance"] = vec(l->irradiance, e, "irradiance");
            o["angular_radius_degrees"] = degrees(l->angular_radius, e, "angular_radius");
        } else if (const auto* l = r_.try_get<ecs::AreaLight>(e)) {
            o["radiance"] = vec(l->radiance, e, "radiance");
            o["width"] = num(l->width, e, "width");
            o["height"] = num(l->height, e, "height");
            o["two_sided"] = l->two_sided;
        }
    }

    Json emitter(const ecs::VplEmitter& v, ecs::Entity e) {
        if (v.light != ecs::null && v.light != e && !error_)
            error_ = fail(str(who(e), ": its VplEmitter names another entity as its light (scene files attach emitters to their light)"));
        return Json{{"paths", v.path_budget}, {"max_bounces", v.max_bounces}, {"seed", v.seed}, {"enabled", v.enabled}};
    }

    Json light_entry(ecs::Entity e) {
        Json o;
        if (kinds(e) > 1 && !error_) error_ = fail(str(who(e), " has more than one light component"));
        if (const Name* n = r_.try_get<Name>(e)) o["name"] = n->value;
        o["type"] = r_.contains<ecs::PointLight>(e) ? "point"
                    : r_.contains<ecs::SpotLight>(e) ? "spot"
                    : r_.contains<ecs::DirectionalLight>(e) ? "directional" : "area";
        const ecs::Transform t = r_.contains<ecs::Transform>(e) ? r_.get<ecs::Transform>(e) : ecs::Transform{};
        o["position"] = vec(t.position, e, "position");
        o["rotation_euler_degrees"] = euler(t.rotation, e);
        if (t.scale != glm::vec3(1.0f)) o["scale"] = vec(t.scale, e, "scale");
        light_values(o, e);
        if (const auto* v = r_.try_get<ecs::VplEmitter>(e)) o["vpl_emitter"] = emitter(*v, e);
        return o;
    }

    Json override_of(const BaseEntity& b) {
        Json o;
        const ecs::Entity e = b.entity;
        if (!r_.valid(e)) {
            o["removed"] = true;
            return o;
        }
        const Name* name = r_.try_get<Name>(e);
        if (name && name->value != b.name) o["name"] = name->value;
        if (!name && !b.name.empty() && !error_) error_ = fail(str("base entity '", b.name, "' lost its name"));
        const bool scene_camera = e == s_.camera;  // its transform and projection go into "camera"
        const auto* t = r_.try_get<ecs::Transform>(e);
        if (t && !scene_camera) {
            const ecs::Transform base = b.transform.value_or(ecs::Transform{});
            if (t->position != base.position) o["position"] = vec(t->position, e, "position");
            if (t->rotation != base.rotation) o["rotation_euler_degrees"] = euler(t->rotation, e);
            if (t->scale != base.scale) o["scale"] = vec(t->scale, e, "scale");
        }
        if (const auto* m = r_.try_get<ecs::Material>(e); m && b.material) {
            if (m->albedo != b.material->albedo) o["albedo"] = vec(m->albedo, e, "albedo");
            if (m->emission != b.material->emission) o["emission"] = vec(m->emission, e, "emission");
        } else if (bool(m) != b.material.has_value() && !error_) {
            error_ = fail(str(who(e), ": a material was added or removed, which a scene file cannot express"));
        }
        const bool light_same = same_optional(r_.try_get<ecs::PointLight>(e), b.point) &&
                                same_optional(r_.try_get<ecs::SpotLight>(e), b.spot) &&
                                same_optional(r_.try_get<ecs::DirectionalLight>(e), b.directional) &&
                                same_optional(r_.try_get<ecs::AreaLight>(e), b.area);
        if (!light_same) {
            const bool kind_same = r_.contains<ecs::PointLight>(e) == b.point.has_value() &&
                                   r_.contains<ecs::SpotLight>(e) == b.spot.has_value() &&
                                   r_.contains<ecs::DirectionalLight>(e) == b.directional.has_value() &&
                                   r_.contains<ecs::AreaLight>(e) == b.area.has_value();
            if (!kind_same && !error_) error_ = fail(str(who(e), ": its light type changed, which a scene file cannot express"));
            light_values(o, e);
        }
        const auto* c = r_.try_get<ecs::Camera>(e);
        if (!scene_camera && !same_optional(c, b.camera)) {
            if (!c || !b.camera) {
                if (!error_) error_ = fail(str(who(e), ": a camera was added or removed, which a scene file cannot express"));
            } else {
                o["fov_y_degrees"] = degrees(c->fov_y, e, "fov_y");
                o["near"] = num(c->z_near, e, "near");
                o["far"] = num(c->z_far, e, "far");
                o["aspect"] = num(c->aspect, e, "aspect");
            }
        }
        const auto* v = r_.try_get<ecs::VplEmitter>(e);
        if (!same_optional(v, b.emitter)) o["vpl_emitter"] = v ? emitter(*v, e) : Json(nullptr);
        return o;
    }

    Json track_entry(ecs::Entity e, const KeyframeTrack* track) {
        Json o;
        const Name* n = r_.try_get<Name>(e);
        o["target"] = n ? n->value : std::string("camera");
        if (!n && e != s_.camera && !error_) error_ = fail(str(who(e), " has an animation but no name"));
        if (!track) {
            o["keys"] = Json::array();
            return o;
        }
        o["loop"] = track->loop;
        Json keys = Json::array();
        for (const Keyframe& k : track->keys) {
            if (!std::isfinite(k.time)) bad(e, "a key time");
            keys.push_back(Json{{"t", k.time}, {"position", vec(k.position, e, "a key position")},
                                {"rotation_euler_degrees", euler(k.rotation, e)}, {"scale", vec(k.scale, e, "a key scale")}});
        }
        o["keys"] = std::move(keys);
        return o;
    }

    static Json setting_value(const std::string& key, const std::string& text) {
        const SettingSpec* spec = find_setting(key);
        if (!spec) return text;
        switch (spec->type) {
        case SettingType::boolean: return text == "on";
        case SettingType::integer: return std::strtoll(text.c_str(), nullptr, 10);
        case SettingType::real: return std::strtod(text.c_str(), nullptr);
        case SettingType::choice: return text;
        }
        return text;
    }

    const Scene& s_;
    const ecs::Registry& r_;
    const SceneFileInfo& info_;
    std::string path_;
    const BaseSnapshot* base_ = nullptr;
    std::optional<Error> error_;
};

}  // namespace

Status save_scene_file(const Scene& scene, const SceneFileInfo& info, const std::string& path) {
    GL_TRY_ASSIGN(const std::string text, Saver(scene, info, path).run());
    const fs::path target(path);
    const fs::path tmp = target.parent_path() / str(".", target.filename().string(), ".tmp", ::getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) return Error{str("cannot write ", path, ": cannot create ", tmp.string())};
        out << text;
        out.flush();
        if (!out) {
            out.close();
            std::error_code ec;
            fs::remove(tmp, ec);
            return Error{str("cannot write ", path, ": write to ", tmp.string(), " failed")};
        }
    }
    std::error_code ec;
    fs::rename(tmp, target, ec);
    if (ec) {
        fs::remove(tmp, ec);
        return Error{str("cannot write ", path, ": rename failed: ", ec.message())};
    }
    return {};
}

}  // namespace rt
