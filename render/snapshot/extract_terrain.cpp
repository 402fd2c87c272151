// Extract of the terrain part of the snapshot (terrain_snapshot.h) and the environment light's SH projection.
#include <algorithm>
#include <cmath>
#include <mutex>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/terrain.h"
#include "ecs/components/transform.h"
#include "render/snapshot/frame_snapshot.h"
#include "runtime/log.h"
#include "runtime/quadrature.h"
#include "runtime/settings.h"
#include "shared/heightfield_sh.h"
#include "shared/surface.h"

namespace render {
namespace {

bool finite3(glm::vec3 v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

using ShRgb = std::array<glm::vec3, 16>;

ShRgb project_uncached(const EnvironmentSnapshot& env, const glm::mat3& rot) {
    std::array<glm::dvec3, 16> acc{};
    const glm::mat3 inv = glm::transpose(rot);
    auto add = [&](glm::vec3 world_dir, glm::vec3 radiance, double weight) {
        const shared::HfSh y = shared::hf_sh_eval(shared::hf_sh_axes(inv * world_dir));
        for (int i = 0; i < 16; ++i) acc[size_t(i)] += glm::dvec3(radiance) * (double(y.c[i]) * weight);
    };
    if (env.kind == ecs::Environment::Kind::equirect && env.texture) {
        const rt::TextureData& t = *env.texture;
        const double dphi = 2.0 * 3.14159265358979323846 / t.width, dtheta = 3.14159265358979323846 / t.height;
        for (int y = 0; y < t.height; ++y) {
            const double theta = (y + 0.5) * dtheta;
            const double w = dphi * dtheta * std::sin(theta);
            for (int x = 0; x < t.width; ++x) {
                const double a = 2.0 * 3.14159265358979323846 * ((x + 0.5) / t.width - 0.5) + env.rotation;
                const glm::vec3 d(float(std::sin(theta) * std::sin(a)), float(std::cos(theta)),
                                  float(-std::sin(theta) * std::cos(a)));
                const float* px = &t.rgba[(size_t(y) * t.width + x) * 4];
                add(d, glm::vec3(px[0], px[1], px[2]) * env.sky, w);
            }
        }
    } else {
        // Analytic kinds: Gauss–Legendre in s = cos θ on each hemisphere of the terrain's axes (the jump at the
        // horizon is then a node-free boundary when the terrain is upright), uniform in azimuth.
        static const auto nodes = [] {
            std::pair<std::vector<double>, std::vector<double>> n;
            rt::gauss_legendre(64, -1.0, 1.0, n.first, n.second);
            return n;
        }();
        const int n_phi = 128;
        for (int half = 0; half < 2; ++half)
            for (size_t i = 0; i < nodes.first.size(); ++i) {
                const double s = half == 0 ? -0.5 + 0.5 * nodes.first[i] : 0.5 + 0.5 * nodes.first[i];
                const double ws = 0.5 * nodes.second[i];
                const double c = std::sqrt(std::max(0.0, 1.0 - s * s));
                for (int k = 0; k < n_phi; ++k) {
                    const double phi = 2.0 * 3.14159265358979323846 * (k + 0.5) / n_phi;
                    const glm::vec3 w_sh(float(c * std::cos(phi)), float(c * std::sin(phi)), float(s));
                    const glm::vec3 d = rot * shared::hf_terrain_axes(w_sh);
                    add(d, environment_radiance(env, d), ws * 2.0 * 3.14159265358979323846 / n_phi);
                }
            }
    }
    ShRgb out;
    for (int i = 0; i < 16; ++i) out[size_t(i)] = glm::vec3(acc[size_t(i)]);
    return out;
}

struct MemoEntry {
    ecs::Environment::Kind kind;
    glm::vec3 sky, ground;
    float rotation;
    const rt::TextureData* texture;
    std::weak_ptr<const rt::TextureData> texture_alive;
    glm::mat3 frame;
    ShRgb sh;
};

uint32_t setting_or(const rt::Settings& s, const char* key, uint32_t fallback) {
    return rt::find_setting(key) ? static_cast<uint32_t>(s.integer(key)) : fallback;
}

}  // namespace

glm::vec3 environment_radiance(const EnvironmentSnapshot& env, glm::vec3 d) {
    if (!env.present) return glm::vec3(0.0f);
    switch (env.kind) {
    case ecs::Environment::Kind::uniform: return d.y >= 0.0f ? env.sky : env.ground;
    case ecs::Environment::Kind::overcast:
        return d.y >= 0.0f ? env.sky * ((1.0f + 2.0f * d.y) / 3.0f) : env.ground;
    case ecs::Environment::Kind::equirect: {
        if (!env.texture) return glm::vec3(0.0f);
        const rt::TextureData& t = *env.texture;
        const float pi = 3.14159265358979f;
        const float u = 0.5f + (std::atan2(d.x, -d.z) - env.rotation) / (2.0f * pi);
        const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / pi;
        glm::uvec4 c;
        const glm::vec4 w = shared::bilinear_weights_and_coords(glm::vec2(u, v), uint32_t(t.width),
                                                                uint32_t(t.height), c);
        auto texel = [&](uint32_t x, uint32_t y) {
            const float* p = &t.rgba[(size_t(y) * t.width + x) * 4];
            return glm::vec3(p[0], p[1], p[2]);
        };
        return env.sky * (texel(c.x, c.y) * w.x + texel(c.z, c.y) * w.y + texel(c.x, c.w) * w.z +
                          texel(c.z, c.w) * w.w);
    }
    }
    return glm::vec3(0.0f);
}

ShRgb project_environment_sh(const EnvironmentSnapshot& env, const glm::mat3& rotation) {
    if (!env.present) return ShRgb{};
    static std::mutex mutex;
    static std::vector<MemoEntry> memo;
    const rt::TextureData* tex = env.kind == ecs::Environment::Kind::equirect ? env.texture.get() : nullptr;
    {
        std::lock_guard<std::mutex> lock(mutex);
        for (const MemoEntry& m : memo)
            if (m.kind == env.kind && m.sky == env.sky && m.ground == env.ground && m.rotation == env.rotation &&
                m.texture == tex && (!tex || !m.texture_alive.expired()) && m.frame == rotation)
                return m.sh;
    }
    const ShRgb sh = project_uncached(env, rotation);
    std::lock_guard<std::mutex> lock(mutex);
    if (memo.size() >= 8) memo.erase(memo.begin());
    memo.push_back({env.kind, env.sky, env.ground, env.rotation, tex,
                    tex ? std::weak_ptr<const rt::TextureData>(env.texture) : std::weak_ptr<const rt::TextureData>(),
                    rotation, sh});
    return sh;
}

rt::Status extract_terrain(const rt::Scene& scene, uint64_t since, bool first, FrameSnapshot& s) {
    const ecs::Registry& reg = scene.registry;

    // --- the environment light (the first Environment; others are ignored with a warning)
    s.environment = EnvironmentSnapshot{};
    s.environment.changed = first || reg.storage_version<ecs::Environment>() > since;
    size_t environments = 0;
    for (auto [e, env] : reg.view<ecs::Environment>().each()) {
        if (environments++ > 0) continue;
        const std::string where = rt::str(scene.name, ": environment (entity ", ecs::to_index(e), ")");
        if (!finite3(env.sky) || !finite3(env.ground) || glm::any(glm::lessThan(env.sky, glm::vec3(0.0f))) ||
            glm::any(glm::lessThan(env.ground, glm::vec3(0.0f))) || !std::isfinite(env.rotation))
            return rt::Error{rt::str(where, ": sky/ground radiance must be finite and >= 0, rotation finite")};
        EnvironmentSnapshot& out = s.environment;
        out.present = true;
        out.kind = env.kind;
        out.sky = env.sky;
        out.ground = env.ground;
        out.rotation = env.rotation;
        out.entity = e;
        out.version = reg.component_version<ecs::Environment>(e);
        if (env.kind == ecs::Environment::Kind::equirect) {
            if (env.texture >= scene.assets.textures.size() || !scene.assets.textures[env.texture])
                return rt::Error{rt::str(where, ": equirect map refers to texture ", env.texture, " of ",
                                         scene.assets.textures.size())};
            out.texture = scene.assets.textures[env.texture];
        }
    }
    if (environments > 1) rt::log_warn(scene.name, ": ", environments, " environments, the first one lights the scene");

    // --- terrains
    TerrainGiParams params;
    params.azimuths = std::clamp(setting_or(s.settings, "terrain.azimuths", params.azimuths), 1u, 64u);
    params.samples_per_level = std::clamp(setting_or(s.settings, "terrain.samples_per_level",
                                                     params.samples_per_level), 1u, 4u);
    params.subsample = std::clamp(setting_or(s.settings, "terrain.subsample", params.subsample), 1u, 4u);
    params.bounces = std::clamp(setting_or(s.settings, "terrain.bounces", params.bounces), 0u, 4u);
    params.key_azimuths = std::clamp(setting_or(s.settings, "terrain.key_swath", params.key_azimuths), 0u, 8u);
    params.enabled = rt::find_setting("terrain.gi") ? s.settings.boolean("terrain.gi") : true;

    s.terrains.clear();
    for (auto [e, terrain, tf] : reg.view<ecs::Terrain, ecs::Transform>().each()) {
        const std::string where = rt::str(scene.name, ": terrain (entity ", ecs::to_index(e), ")");
        if (terrain.height_field >= scene.assets.height_fields.size() || !scene.assets.height_fields[terrain.height_field])
            return rt::Error{rt::str(where, ": refers to height field ", terrain.height_field, " of ",
                                     scene.assets.height_fields.size())};
        const auto& heights = scene.assets.height_fields[terrain.height_field];
        if (heights->width < 2 || heights->depth < 2 ||
            heights->heights.size() != size_t(heights->width) * size_t(heights->depth))
            return rt::Error{rt::str(where, ": height field '", heights->name, "' is ", heights->width, " x ",
                                     heights->depth, " with ", heights->heights.size(), " heights")};
        const uint32_t key = static_cast<uint32_t>(e);
        auto inst = std::find_if(s.instances.begin(), s.instances.end(),
                                 [&](const shared::GpuInstance& i) { return i.entity == key; });
        if (inst == s.instances.end())
            return rt::Error{rt::str(where, ": has no drawn mesh (a terrain needs its Mesh and Material: "
                                            "rt::add_terrain builds them)")};
        const glm::vec3 sc = tf.scale;
        if (!(sc.x > 0.0f && sc.y > 0.0f && sc.z > 0.0f) || std::abs(sc.x - sc.z) > 1e-4f * sc.x)
            return rt::Error{rt::str(where, ": Transform scale (", sc.x, ", ", sc.y, ", ", sc.z,
                                     ") must be positive with equal x and z")};
        if (!(terrain.cell_size > 0.0f) || !std::isfinite(terrain.cell_size) || !std::isfinite(terrain.height_scale))
            return rt::Error{rt::str(where, ": cell size ", terrain.cell_size, ", height scale ", terrain.height_scale)};
        TerrainSnapshot t;
        t.entity = e;
        t.instance = static_cast<uint32_t>(inst - s.instances.begin());
        t.material = inst->material;
        t.heights = heights;
        t.width = heights->width;
        t.depth = heights->depth;
        t.cell = terrain.cell_size * sc.x;
        t.height_scale = terrain.height_scale * sc.y;
        t.frame = glm::mat4_cast(glm::normalize(tf.rotation));
        t.frame[3] = glm::vec4(tf.position, 1.0f);
        t.inv_frame = glm::inverse(t.frame);
        t.environment_sh = project_environment_sh(s.environment, glm::mat3(t.frame));
        t.gi = params;
        t.version = std::max({reg.component_version<ecs::Terrain>(e), reg.component_version<ecs::Transform>(e),
                              reg.component_version<ecs::Material>(e), reg.component_version<ecs::Mesh>(e)});
        t.heights_revision = heights->revision;
        t.changed = first || t.version > since;
        s.terrains.push_back(std::move(t));
    }
    return {};
}

}  // namespace render
