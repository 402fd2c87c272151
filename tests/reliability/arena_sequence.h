// The animated `arena` built-in scene as the reliability tests drive it: the update phase (rt::animate: the
// orbiting point lights, the rolling ball, the camera path) at frame i's time, then one extract per frame with
// a single Extractor, as cli::FrameLoop does. Optionally the sun also emits VPLs, so that every frame runs the
// whole indirect path (VPL generation, LGH build, splat, shadow trace, temporal filter, denoise): the arena's
// point lights move every frame, so its emitters count as changed and the VPLs and the LGH are rebuilt each frame.
#pragma once
#include <cstdint>
#include <memory>

#include "render/snapshot/extract.h"
#include "render/snapshot/frame_snapshot.h"
#include "runtime/error.h"
#include "runtime/scene/scene.h"
#include "runtime/settings.h"

namespace reliability {

struct ArenaConfig {
    int width = 64, height = 64;
    uint32_t sun_vpl_paths = 0;     // 0: the arena as built in (no VPL emitter: gbuffer, direct, compose, tonemap)
    uint32_t sun_vpl_bounces = 2;
    rt::Settings settings;          // over the scene's
};

class ArenaSequence {
public:
    static rt::Result<std::unique_ptr<ArenaSequence>> create(const ArenaConfig& config);

    // Advances the animation to frame `index` (its time is index x the scene's frame length) and extracts it.
    // Frames are meant to be taken in increasing order (the extractor keeps last frame's matrices).
    rt::Result<render::FrameSnapshot> snapshot(uint64_t index);

    const ArenaConfig& config() const { return config_; }
    rt::Scene& scene() { return scene_; }

private:
    ArenaSequence() = default;
    ArenaConfig config_;
    rt::Scene scene_;
    render::Extractor extractor_;
};

// Settings of the long-run and determinism frames: the arena's own, with the temporal filter on from frame 1
// (as `--frames N` does).
rt::Settings sequence_settings();

// Resident set size of this process in bytes (/proc/self/statm), 0 if unreadable.
uint64_t resident_bytes();
// Bytes handed out by malloc and not yet freed, over all arenas, mmapped chunks included (mallinfo2).
uint64_t heap_in_use_bytes();

}  // namespace reliability
