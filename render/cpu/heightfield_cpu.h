// The CPU mirror of the height-field GI passes (render/passes/heightfield.h): the same stages on host arrays,
// through the same shared functions (shaders/shared/heightfield_march.h), TBB-parallel over receivers and
// samples. Stage outputs "terrain.gi", "terrain.sky", "terrain.indirect"; the texture-space intermediates
// (pyramids, SH per receiver) are returned for the tests.
#pragma once
#include <vector>

#include "render/cpu/cpu_renderer.h"
#include "render/snapshot/frame_snapshot.h"
#include "runtime/image.h"
#include "shared/heightfield.h"

namespace render::cpu {

struct HeightfieldTerrainCpu {
    shared::HfParams params{};
    std::vector<float> heights;       // height pyramid (metres), all levels
    std::vector<glm::vec4> radiance;  // radiance pyramid of the last bounce
    std::vector<float> vis;           // visibility SH (order 4), 16 per receiver
    std::vector<glm::vec3> sky;       // visibility ⊗ environment, SH l <= 2, 9 per receiver
    std::vector<glm::vec3> indirect;  // indirect incident radiance SH (all bounces), l <= 2, 9 per receiver
    std::vector<glm::vec3> key;       // key-light swath visibility ⊗ key light, 9 per receiver (option; else empty)
};

// The texture-space stages of one terrain (pyramids, visibility, bounces, indirect).
HeightfieldTerrainCpu cpu_heightfield_terrain(const FrameSnapshot& snap, const TerrainSnapshot& terrain);

struct HeightfieldCpu {
    rt::Image gi, sky, indirect;                // per pixel; zero off the terrains
    rt::Image key;                              // "terrain.key" with the key swath option, else empty
    std::vector<HeightfieldTerrainCpu> terrains;
};

// Every terrain of the snapshot, shaded at the pixels of the G-buffer.
HeightfieldCpu cpu_heightfield(const FrameSnapshot& snap, const GBufferImages& g);

}  // namespace render::cpu
