// Temporal filtering (issue L6, DESIGN.md §7): the `temporal` pass accumulates the shadow ratio's terms S and U
// over frames through reprojected, persistent history (render/graph/history.h: imported, never aliased), between
// the shadow trace (and the interleave filter) and the ratio denoise; shared/temporal.h has the rules.
//   history "temporal.s", "temporal.u"   RGBA32F  accumulated S and U (what the denoise reads this frame)
//           "temporal.surface"           RGBA32F  the surface each pixel saw: normal, view depth
//           "temporal.state"             RGBA32UI instance + 1, history length n, the splat's luminance (float bits)
//           "temporal.indirect"          RGBA32F  the accumulated final indirect (temporal.indirect = on only)
// Each is imported twice per frame: "<name>.previous" (last frame's, read) and "<name>" (this frame's, written).
// With temporal.indirect the `temporal-indirect` pass also accumulates the shadowed indirect after the ratio
// denoise, with the history lengths the S and U filter chose.
// temporal = off, or a frame without shadow samples, has no temporal pass and leaves the history untouched; the
// next frame that filters again starts without history.
#pragma once
#include "render/graph/history.h"
#include "render/passes/gbuffer.h"
#include "render/passes/lgh_shadow.h"
#include "render/passes/pass_env.h"
#include "shared/temporal.h"

namespace render::passes {

struct TemporalOptions {
    bool enabled = false;   // temporal (auto: on from the second frame of a sequence, snapshot frame > 0)
    bool indirect = false;  // temporal.indirect: the final indirect is accumulated as well
    shared::TemporalParams params{};   // thresholds and the history cap from the settings (size and flags per frame)
};
TemporalOptions temporal_options(const FrameSnapshot& snap);

// The persistent images of the filter, recreated when the output size changes.
class TemporalHistory {
public:
    // Makes sure images of w x h exist; `valid` false when they were just (re)created.
    rt::Status reserve(vk::Context& ctx, uint32_t w, uint32_t h);
    // Whether the history holds last frame's result (written by the frame just before this one).
    bool valid() const { return written_last_frame_; }
    // The final indirect's images (w x h of the last reserve()), created on first use.
    rt::Status reserve_indirect(vk::Context& ctx);
    bool indirect_valid() const { return indirect_written_last_frame_; }
    // After a frame: keeps the images' states and swaps them when this frame filtered (`filtered`; the final
    // indirect's when `filtered_indirect`), and records whether the next frame may read them.
    void end_frame(const graph::FrameGraph& g, bool filtered, bool filtered_indirect);
    // Device memory its images hold; and what they will hold after reserve(w, h) (and reserve_indirect() when
    // `indirect`), asked of the driver, nothing allocated: for the memory budget.
    uint64_t memory_bytes() const;
    rt::Result<uint64_t> memory_bytes_after(vk::Context& ctx, uint32_t w, uint32_t h, bool indirect) const;
    // The next frame must not read the history (e.g. the frame is rendered again after an LGH refit).
    void invalidate() { written_last_frame_ = indirect_written_last_frame_ = false; }

    // After end_frame(): what the frame just wrote to history image `name` ("temporal.s", "temporal.u",
    // "temporal.surface", "temporal.state", "temporal.indirect"), as raw texels; its format through `format`.
    rt::Result<std::vector<uint8_t>> download(vk::Context& ctx, const std::string& name, VkFormat& format) const;

    struct Imported {
        graph::PersistentImage::Handles s, u, surface, state;
    };
    Imported import_into(graph::FrameGraph& g);
    graph::PersistentImage::Handles import_indirect(graph::FrameGraph& g);

private:
    graph::PersistentImage s_, u_, surface_, state_, indirect_;
    uint32_t width_ = 0, height_ = 0, indirect_width_ = 0, indirect_height_ = 0;
    bool written_last_frame_ = false, indirect_written_last_frame_ = false;
};

struct TemporalImages {
    ImageHandle s, u;   // this frame's filtered S and U ("temporal.s", "temporal.u")
    ImageHandle state;  // "temporal.state": instance + 1, history length, splat luminance per pixel
    ImageHandle prev_surface, prev_state;   // last frame's, for the final indirect's reprojection
};

// The temporal pass over the (screen-space) S and U; `splat` is the unshadowed splat they belong to.
rt::Result<TemporalImages> add_temporal(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, ImageHandle splat,
                                        const ShadowImages& su,
                                        TemporalHistory& history, const TemporalOptions& options, bool lights_changed);

// temporal.indirect: the `temporal-indirect` pass over the denoised `indirect`, after add_temporal() of the same
// frame (`ti`); returns this frame's accumulated indirect ("temporal.indirect").
rt::Result<ImageHandle> add_temporal_indirect(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb, ImageHandle indirect,
                                              const TemporalImages& ti, TemporalHistory& history,
                                              const TemporalOptions& options);

}  // namespace render::passes
