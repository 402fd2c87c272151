// The built-in `terrain` scene (issue H1): an animated procedural height field (ridged fBm mountains with
// valleys, 256 x 256 samples = 130k triangles, 0.5 m cells) under a low sun and an overcast sky
// (ecs::Environment), seen from above one corner. Its heights evolve with time (AnimatedTerrain), so `--frames
// N` exercises the BVH refit and the per-frame rebuild of the height-field GI.
#pragma once
#include "runtime/scene/scene.h"

namespace rt {

struct TerrainSceneOptions {
    int samples = 256;          // height samples a side
    float cell_size = 0.5f;     // metres
    float relief = 28.0f;       // metres between the lowest and highest possible heights
    bool animated = true;
    bool sun = true;
};

Scene make_terrain_scene(const TerrainSceneOptions& options);

}  // namespace rt
