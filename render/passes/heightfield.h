// Height-field GI (issue H1; notes A, after Nowrouzezahrai & Snyder 2009): the GPU passes that light the
// snapshot's terrains with the environment (soft sky shadows) and with interreflections between terrain
// points. Texture-space: the receivers are the height samples (every `subsample`-th), so the result does not
// depend on the camera, and it is rebuilt only when the terrain, the lights, the environment or the method's
// parameters change; each frame only the shading pass runs.
//
// Rebuild (per terrain, when its key changed):
//   heightfield-upload             heights (level 0) staging -> GPU
//   heightfield-height-pyramid     levels 1.. as 2x2 averages
//   heightfield-visibility         per receiver: m azimuths, multi-resolution horizon, NLP -> SH visibility,
//                                  times the environment (SH product; l <= 2 stored)
//   per bounce b:
//     heightfield-bounce.b         per sample: the exitant radiance of bounce b-1 (b = 1: sky through the
//                                  visibility SH + the analytic lights with the terrain's own shadows, i.e.
//                                  computed here, not taken from the screen-space direct pass, so terrain
//                                  outside the view still bounces light; b > 1: the previous bounce's indirect)
//     heightfield-radiance-pyramid.b
//     heightfield-indirect.b       per receiver: casting sets along m azimuths -> NLP -> SH incident radiance
// Every frame:
//   heightfield-params             the terrain's constants (vkCmdUpdateBuffer)
//   heightfield-shade              per pixel of the terrain (G-buffer id): sky + indirect, other pixels 0
// Outputs: "terrain.gi" (sky + indirect: one compose term), "terrain.sky", "terrain.indirect", and with the key
// swath option "terrain.key" (the key light through an m = 3 restricted swath; not composed: the direct pass
// lights the terrain with it exactly, this is for comparison).
// The analytic lights' direct light on the terrain stays with the direct pass (not added here).
#pragma once
#include <memory>

#include "render/passes/gbuffer.h"
#include "render/passes/pass_env.h"

namespace render::passes {

// The terrains' persistent GPU state across frames (pyramids, SH buffers, the key they were built for).
class HeightfieldCache {
public:
    HeightfieldCache();
    ~HeightfieldCache();
    HeightfieldCache(const HeightfieldCache&) = delete;
    HeightfieldCache& operator=(const HeightfieldCache&) = delete;

    // Bytes of GPU memory held (all terrains: pyramids, SH buffers, staging, constants).
    size_t bytes() const;
    // Whether the last add_heightfield() rebuilt terrain `index`'s SH.
    bool rebuilt(size_t index) const;
    // The persistent buffers of terrain `index` (null handles when absent): for tests and the CPU comparison.
    struct Buffers {
        VkBuffer heights = VK_NULL_HANDLE, radiance = VK_NULL_HANDLE, sky = VK_NULL_HANDLE, indirect = VK_NULL_HANDLE;
        // floats; `sky` holds the sky product V ⊗ L_env (9 RGB per receiver), `indirect` 9 RGB per receiver
        size_t heights_count = 0, radiance_count = 0, sky_count = 0, indirect_count = 0;
    };
    Buffers buffers(size_t index) const;
    // Downloads a buffer of terrain `index` ("heights", "radiance", "sky", "indirect") after a frame executed.
    rt::Result<std::vector<float>> download(vk::Context& ctx, size_t index, const std::string& which) const;

    struct Impl;
    Impl& impl() { return *impl_; }

private:
    std::unique_ptr<Impl> impl_;
};

struct HeightfieldOutputs {
    ImageHandle gi, sky, indirect;
    ImageHandle key;   // "terrain.key" when the key swath is on (TerrainGiParams::key_azimuths), else invalid
};

// Adds the passes for every terrain of env.snap (none when it has no terrain or terrain GI is off: then the
// handles are invalid).
rt::Result<HeightfieldOutputs> add_heightfield(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                              HeightfieldCache& cache);

}  // namespace render::passes
