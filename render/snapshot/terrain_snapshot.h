// The terrain part of a FrameSnapshot (issue H1): the frame's height-field terrains and its environment light,
// as the height-field GI passes (render/passes/heightfield*) and their CPU mirror read them. Filled by
// extract_terrain() (extract_terrain.cpp), called once from Extractor::extract.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "ecs/components/environment.h"
#include "ecs/entity.h"
#include "runtime/error.h"
#include "runtime/scene/scene.h"

namespace render {

struct FrameSnapshot;

// Method parameters (settings `terrain.*` when the settings table has them, else these defaults).
struct TerrainGiParams {
    uint32_t azimuths = 32;          // m: azimuthal directions of the full swath (environment and indirect)
    uint32_t samples_per_level = 2;  // s: samples per pyramid level along an azimuth (1 = SN08's one per level)
    uint32_t subsample = 1;          // receiver spacing in height samples: 1 = every sample, 2 = "2x sub-sampling"
    uint32_t bounces = 1;            // interreflection bounces (0 = sky light only)
    uint32_t key_azimuths = 0;       // restricted swath for the key light (the first directional light), for
                                     // comparison with the direct pass: 0 = off, 3 as in the talk ("terrain.key")
    float key_delta = 0.5236f;       // spacing of the key swath's azimuths (π/6: the swath's tents span ±60°,
                                     // about the angular resolution of order-4 SH)
    bool enabled = true;
};

// The environment light: what ecs::Environment says, plus the world-space evaluation the references use.
struct EnvironmentSnapshot {
    bool present = false;
    ecs::Environment::Kind kind = ecs::Environment::Kind::uniform;
    glm::vec3 sky{0.0f}, ground{0.0f};
    float rotation = 0.0f;
    std::shared_ptr<const rt::TextureData> texture;  // equirect
    ecs::Entity entity = ecs::null;
    uint64_t version = 0;    // registry tick of its last change (0 when absent)
    bool changed = true;     // changed since the extractor's previous snapshot
};

// Radiance of the environment arriving from world direction `dir` (unit), W/(m²·sr): the exact function
// (ecs/components/environment.h), zero when absent.
glm::vec3 environment_radiance(const EnvironmentSnapshot& env, glm::vec3 dir);

// SH (order 4, RGB) of the environment in a terrain's SH axes (shared/heightfield_sh.h): y_i = ∫ L(R·w) Y_i(w) dω,
// R = the terrain frame's rotation (terrain -> world). Quadrature: 64 Gauss–Legendre nodes per hemisphere in
// cos θ x 128 azimuths for the analytic kinds (split at the horizon, where they jump); the texel sum with
// solid-angle weights for an equirect map. Memoised per (environment, rotation).
std::array<glm::vec3, 16> project_environment_sh(const EnvironmentSnapshot& env, const glm::mat3& rotation);

struct TerrainSnapshot {
    ecs::Entity entity = ecs::null;
    uint32_t instance = 0;     // index into FrameSnapshot::instances (its G-buffer id is instance + 1)
    uint32_t material = 0;     // index into FrameSnapshot::materials
    std::shared_ptr<const rt::HeightFieldData> heights;
    int width = 0, depth = 0;  // samples
    float cell = 1.0f;         // metres between samples (Terrain::cell_size x the Transform's horizontal scale)
    float height_scale = 1.0f; // metres per stored unit (Terrain::height_scale x the Transform's y scale)
    glm::mat4 frame{1.0f};     // terrain frame (metres, rotation + translation only) -> world
    glm::mat4 inv_frame{1.0f};
    std::array<glm::vec3, 16> environment_sh{};  // the environment in this terrain's SH axes
    TerrainGiParams gi;
    // Change tracking: `version` is the registry tick of the last change to the entity's Terrain, Transform,
    // Material or Mesh; `changed` says whether that (or the height field) changed since the previous snapshot.
    uint64_t version = 0;
    uint32_t heights_revision = 0;
    bool changed = true;
};

// Fills snap.terrains and snap.environment from the scene (called by Extractor::extract after the instances,
// materials and lights are in `snap`). `since` is the registry tick of the previous extract, `first` whether
// there was none.
rt::Status extract_terrain(const rt::Scene& scene, uint64_t since, bool first, FrameSnapshot& snap);

}  // namespace render
