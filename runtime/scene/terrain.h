// Terrain for the height-field GI path (issue H1): height fields generated in code (fBm value noise with
// ridges, a single analytic ridge, flat), loaded from 16-bit PNG or EXR (terrain_io.cpp), the triangulated
// terrain mesh (2 triangles per cell, vertex normals by central differences — shared/heightfield.h's
// hf_normal, the formula the GI passes use for their texels), terrain entities, and an animated procedural
// height field whose update-phase system replaces the heights and the mesh (same topology, higher revision:
// the renderer refits the terrain's BVH instead of rebuilding it).
#pragma once
#include <cstdint>
#include <string>

#include <glm/vec3.hpp>

#include "ecs/components/conventions.h"
#include "ecs/entity.h"
#include "ecs/schedule.h"
#include "runtime/error.h"
#include "runtime/scene/scene.h"

namespace rt {

// Noise for generated height fields: `octaves` octaves of value noise (quintic interpolation of hashed lattice
// values, shared/random.h), octave k at frequency base_frequency·lacunarity^k cycles across the field's larger
// side and amplitude gain^k; each octave is blended toward its ridged form (1 - |2n - 1|)² by `ridge`. The sum
// is normalised to [0, 1] (divided by Σ gain^k) and scaled by `amplitude` (stored units).
struct TerrainNoise {
    uint32_t seed = 1;
    int octaves = 6;
    float base_frequency = 2.0f;
    float lacunarity = 2.0f;
    float gain = 0.5f;
    float ridge = 0.0f;      // 0 = fBm, 1 = ridged
    float amplitude = 1.0f;
};

// Noise value at field coordinates (x, z) in [0, 1] (scaled by the larger side) and time coordinate t
// (a third noise dimension: heights evolve smoothly with t).
float terrain_noise(const TerrainNoise& noise, float x, float z, float t = 0.0f);

// A width x depth field of terrain_noise values (time t).
HeightFieldData generate_height_field(int width, int depth, const TerrainNoise& noise, float t = 0.0f,
                                      std::string name = "generated");
// A straight ridge along z at sample column x0 with a triangular profile: height peak·max(0, 1 - |x - x0|/half_width).
HeightFieldData ridge_height_field(int width, int depth, float x0, float half_width, float peak,
                                   std::string name = "ridge");
HeightFieldData flat_height_field(int width, int depth, float height = 0.0f, std::string name = "flat");

// Checks size (at least 2 x 2, at most 32768 a side), heights count and finite values.
Status validate_height_field(const HeightFieldData& heights, const std::string& where);

// The triangulated height field in the terrain's local space: vertex (i, j) at (i·cell, h·height_scale, j·cell),
// uv (i/(W-1), j/(D-1)), normals by central differences, two triangles per cell facing +Y.
MeshData terrain_mesh(const HeightFieldData& heights, float cell_size, float height_scale, std::string name);
// Moves an existing terrain mesh of the same size to new heights: same topology and uvs, new positions and
// normals, revision + 1.
MeshData refresh_terrain_mesh(const MeshData& previous, const HeightFieldData& heights, float cell_size,
                              float height_scale);

// Reads a height field from a 16-bit (or 8-bit) PNG or an EXR/TIFF: the first channel, as stored (no colour
// decoding; integer formats map to [0, 1]). terrain_io.cpp.
Result<HeightFieldData> load_height_field(const std::string& path);
// Reads an equirect (latitude-longitude) environment map (EXR, linear) into the scene's textures; its handle.
Result<uint32_t> load_environment_map(Scene& scene, const std::string& path);

struct TerrainDesc {
    std::string name = "terrain";
    float cell_size = 1.0f;        // metres between samples
    float height_scale = 1.0f;     // metres per stored unit
    glm::vec3 position{0.0f};      // world position of sample (0, 0) at height 0
    glm::vec3 albedo{0.5f};
    uint32_t albedo_texture = ecs::no_handle;
};

// Adds a terrain entity: Transform, Mesh (terrain_mesh), Material, Terrain, Name. Checks the height field.
Result<ecs::Entity> add_terrain(Scene& scene, HeightFieldData heights, const TerrainDesc& desc);

// Component: the terrain's heights are `base` (static) plus `wave` evaluated at time coordinate
// speed·seconds, recomputed by animate_terrain every frame whose time differs from the last one evaluated.
struct AnimatedTerrain {
    TerrainNoise base;
    TerrainNoise wave;
    float speed = 0.1f;
    double evaluated_time = 0.0;   // time the current heights belong to (maintained by animate_terrain)
};

// Heights of an animated terrain at time t (seconds).
HeightFieldData animated_heights(const AnimatedTerrain& anim, int width, int depth, double t, std::string name);

// The update-phase system: for every entity with AnimatedTerrain + Terrain + Mesh, replaces the height field
// and the mesh (same topology, revisions + 1) and patches Terrain so extract sees the change.
void animate_terrain(Scene& scene, const ecs::FrameContext& ctx);
// animate_terrain bound to `scene`, for ecs::Schedule::add(ecs::Phase::update, "animate-terrain", ...).
ecs::System terrain_animation_system(Scene& scene);

}  // namespace rt
