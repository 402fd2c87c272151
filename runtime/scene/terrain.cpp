#include "runtime/scene/terrain.h"

#include <algorithm>
#include <cmath>

#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "ecs/components/terrain.h"
#include "ecs/components/transform.h"
#include "shared/heightfield.h"
#include "shared/random.h"

namespace rt {
namespace {

float lattice(uint32_t seed, int x, int y, int z) {
    return shared::u32_to_unit(
        shared::hash4(seed, static_cast<uint32_t>(x), static_cast<uint32_t>(y), static_cast<uint32_t>(z)));
}

float quintic(float t) { return t * t * t * (t * (t * 6.0f - 15.0f) + 10.0f); }

// Value noise in [0, 1): trilinear blend (quintic weights) of hashed lattice values.
float value_noise(uint32_t seed, float x, float y, float z) {
    const float fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int ix = static_cast<int>(fx), iy = static_cast<int>(fy), iz = static_cast<int>(fz);
    const float tx = quintic(x - fx), ty = quintic(y - fy), tz = quintic(z - fz);
    float v[2];
    for (int k = 0; k < 2; ++k) {
        const float a = lattice(seed, ix, iy, iz + k), b = lattice(seed, ix + 1, iy, iz + k);
        const float c = lattice(seed, ix, iy + 1, iz + k), d = lattice(seed, ix + 1, iy + 1, iz + k);
        const float ab = a + (b - a) * tx, cd = c + (d - c) * tx;
        v[k] = ab + (cd - ab) * ty;
    }
    return v[0] + (v[1] - v[0]) * tz;
}

}  // namespace

float terrain_noise(const TerrainNoise& n, float x, float z, float t) {
    float sum = 0.0f, norm = 0.0f, amp = 1.0f, freq = n.base_frequency;
    for (int k = 0; k < n.octaves; ++k) {
        const uint32_t seed = shared::hash2(n.seed, static_cast<uint32_t>(k));
        // Offset each octave so lattice points do not line up across octaves.
        const float off = 17.31f * float(k);
        const float v = value_noise(seed, x * freq + off, z * freq - off, t + 0.5f * off);
        const float r = 1.0f - std::abs(2.0f * v - 1.0f);
        sum += amp * (v + (r * r - v) * n.ridge);
        norm += amp;
        amp *= n.gain;
        freq *= n.lacunarity;
    }
    return norm > 0.0f ? n.amplitude * sum / norm : 0.0f;
}

HeightFieldData generate_height_field(int width, int depth, const TerrainNoise& noise, float t, std::string name) {
    HeightFieldData h;
    h.name = std::move(name);
    h.width = width;
    h.depth = depth;
    h.heights.resize(static_cast<size_t>(std::max(width, 0)) * std::max(depth, 0));
    const float scale = 1.0f / float(std::max(std::max(width, depth) - 1, 1));
    for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i)
            h.heights[size_t(j) * width + i] = terrain_noise(noise, float(i) * scale, float(j) * scale, t);
    return h;
}

HeightFieldData ridge_height_field(int width, int depth, float x0, float half_width, float peak, std::string name) {
    HeightFieldData h;
    h.name = std::move(name);
    h.width = width;
    h.depth = depth;
    h.heights.resize(static_cast<size_t>(std::max(width, 0)) * std::max(depth, 0));
    for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i)
            h.heights[size_t(j) * width + i] = peak * std::max(0.0f, 1.0f - std::abs(float(i) - x0) / half_width);
    return h;
}

HeightFieldData flat_height_field(int width, int depth, float height, std::string name) {
    HeightFieldData h;
    h.name = std::move(name);
    h.width = width;
    h.depth = depth;
    h.heights.assign(static_cast<size_t>(std::max(width, 0)) * std::max(depth, 0), height);
    return h;
}

Status validate_height_field(const HeightFieldData& h, const std::string& where) {
    if (h.width < 2 || h.depth < 2 || h.width > 32768 || h.depth > 32768)
        return Error{str(where, ": height field '", h.name, "' is ", h.width, " x ", h.depth,
                         " samples (need 2 to 32768 a side)")};
    if (h.heights.size() != size_t(h.width) * size_t(h.depth))
        return Error{str(where, ": height field '", h.name, "' has ", h.heights.size(), " heights for ", h.width,
                         " x ", h.depth, " samples")};
    for (size_t i = 0; i < h.heights.size(); ++i)
        if (!std::isfinite(h.heights[i]))
            return Error{str(where, ": height field '", h.name, "' sample ", i % size_t(h.width), ", ",
                             i / size_t(h.width), " is not finite")};
    return {};
}

namespace {

void fill_positions_normals(MeshData& m, const HeightFieldData& h, float cell, float hs) {
    const int w = h.width, d = h.depth;
    m.positions.resize(size_t(w) * d);
    m.normals.resize(size_t(w) * d);
    auto at = [&](int i, int j) { return h.heights[size_t(j) * w + i] * hs; };
    for (int j = 0; j < d; ++j)
        for (int i = 0; i < w; ++i) {
            const size_t v = size_t(j) * w + i;
            m.positions[v] = glm::vec3(float(i) * cell, at(i, j), float(j) * cell);
            const int il = std::max(i - 1, 0), ir = std::min(i + 1, w - 1);
            const int jd = std::max(j - 1, 0), ju = std::min(j + 1, d - 1);
            m.normals[v] = shared::hf_normal(at(il, j), at(ir, j), at(i, jd), at(i, ju),
                                             float(std::max(ir - il, 1)) * cell, float(std::max(ju - jd, 1)) * cell);
        }
}

}  // namespace

MeshData terrain_mesh(const HeightFieldData& h, float cell, float hs, std::string name) {
    MeshData m;
    m.name = std::move(name);
    const int w = h.width, d = h.depth;
    if (w < 2 || d < 2 || h.heights.size() != size_t(w) * size_t(d)) return m;
    fill_positions_normals(m, h, cell, hs);
    m.uvs.resize(size_t(w) * d);
    for (int j = 0; j < d; ++j)
        for (int i = 0; i < w; ++i)
            m.uvs[size_t(j) * w + i] = shared::hf_sample_uv(uint32_t(i), uint32_t(j), uint32_t(w), uint32_t(d));
    m.triangles.reserve(size_t(w - 1) * (d - 1) * 2);
    for (int j = 0; j + 1 < d; ++j)
        for (int i = 0; i + 1 < w; ++i) {
            const uint32_t v00 = uint32_t(j * w + i), v10 = v00 + 1, v01 = v00 + uint32_t(w), v11 = v01 + 1;
            m.triangles.emplace_back(v00, v01, v10);  // counter-clockwise seen from +Y
            m.triangles.emplace_back(v10, v01, v11);
        }
    return m;
}

MeshData refresh_terrain_mesh(const MeshData& previous, const HeightFieldData& h, float cell, float hs) {
    MeshData m;
    m.name = previous.name;
    m.uvs = previous.uvs;
    m.triangles = previous.triangles;
    fill_positions_normals(m, h, cell, hs);
    m.revision = previous.revision + 1;
    return m;
}

Result<ecs::Entity> add_terrain(Scene& s, HeightFieldData heights, const TerrainDesc& desc) {
    GL_TRY(validate_height_field(heights, str(s.name, ": terrain '", desc.name, "'")));
    if (!(desc.cell_size > 0.0f) || !std::isfinite(desc.cell_size) || !std::isfinite(desc.height_scale))
        return Error{str(s.name, ": terrain '", desc.name, "': cell size ", desc.cell_size, ", height scale ",
                         desc.height_scale, " (need a finite cell size > 0)")};
    MeshData mesh = terrain_mesh(heights, desc.cell_size, desc.height_scale, desc.name);
    ecs::Entity e = s.registry.create();
    ecs::Transform t;
    t.position = desc.position;
    s.registry.emplace<ecs::Transform>(e, t);
    s.registry.emplace<ecs::Mesh>(e, ecs::Mesh{s.assets.add_mesh(std::move(mesh))});
    ecs::Material m;
    m.albedo = desc.albedo;
    m.albedo_texture = desc.albedo_texture;
    m.material_id = static_cast<uint32_t>(s.registry.storage<ecs::Material>().size());
    s.registry.emplace<ecs::Material>(e, m);
    ecs::Terrain terrain;
    terrain.height_field = s.assets.add_height_field(std::move(heights));
    terrain.cell_size = desc.cell_size;
    terrain.height_scale = desc.height_scale;
    s.registry.emplace<ecs::Terrain>(e, terrain);
    s.registry.emplace<Name>(e, Name{desc.name});
    return e;
}

HeightFieldData animated_heights(const AnimatedTerrain& a, int width, int depth, double t, std::string name) {
    HeightFieldData h = generate_height_field(width, depth, a.base, 0.0f, std::move(name));
    const float scale = 1.0f / float(std::max(std::max(width, depth) - 1, 1));
    const float tc = static_cast<float>(t * a.speed);
    for (int j = 0; j < depth; ++j)
        for (int i = 0; i < width; ++i)
            h.heights[size_t(j) * width + i] += terrain_noise(a.wave, float(i) * scale, float(j) * scale, tc);
    return h;
}

void animate_terrain(Scene& s, const ecs::FrameContext& ctx) {
    std::vector<ecs::Entity> todo;
    for (auto [e, anim, terrain, mesh] : s.registry.view<AnimatedTerrain, ecs::Terrain, ecs::Mesh>().each())
        if (anim.evaluated_time != ctx.time && terrain.height_field < s.assets.height_fields.size() &&
            mesh.geometry < s.assets.meshes.size())
            todo.push_back(e);
    for (ecs::Entity e : todo) {
        const AnimatedTerrain& anim = s.registry.get<AnimatedTerrain>(e);
        const ecs::Terrain& terrain = s.registry.get<ecs::Terrain>(e);
        const ecs::Mesh& mesh = s.registry.get<ecs::Mesh>(e);
        const HeightFieldData& old = *s.assets.height_fields[terrain.height_field];
        HeightFieldData h = animated_heights(anim, old.width, old.depth, ctx.time, old.name);
        h.revision = old.revision + 1;
        const MeshData& old_mesh = *s.assets.meshes[mesh.geometry];
        s.assets.meshes[mesh.geometry] = std::make_shared<const MeshData>(
            refresh_terrain_mesh(old_mesh, h, terrain.cell_size, terrain.height_scale));
        s.assets.height_fields[terrain.height_field] = std::make_shared<const HeightFieldData>(std::move(h));
        s.registry.patch<AnimatedTerrain>(e, [&](AnimatedTerrain& a) { a.evaluated_time = ctx.time; });
        s.registry.patch<ecs::Terrain>(e, [](ecs::Terrain&) {});  // the heights changed
    }
}

ecs::System terrain_animation_system(Scene& scene) {
    return [&scene](ecs::Registry&, const ecs::FrameContext& ctx) { animate_terrain(scene, ctx); };
}

}  // namespace rt
