// A persistent, double-buffered image owned outside the graph (temporal history): each frame imports last
// frame's image to read and this frame's to write, then end_frame() keeps their final states and swaps.
// Imports are never pooled or aliased, so the history survives between frames untouched.
#pragma once
#include <string>

#include "render/graph/graph.h"
#include "render/vk/image.h"

namespace render::graph {

class PersistentImage {
public:
    struct Handles {
        ImageHandle previous, current;
    };

    PersistentImage() = default;
    // Two images of `desc`, cleared to zero, so the first frame's history is defined.
    static rt::Result<PersistentImage> create(vk::Context& ctx, const vk::ImageDesc& desc);
    // Around two images the caller owns (tests on the null backend).
    static PersistentImage wrap(const ImportedImage& a, const ImportedImage& b);

    // Imports last frame's image as "<name>.previous" (read it) and this frame's as "<name>" (write it).
    Handles import_into(FrameGraph& graph, const std::string& name);
    // After the frame executed: both images take their final states from the plan; then they swap.
    void end_frame(const FrameGraph& graph);

    const ImportedImage& previous() const { return slots_[current_ ^ 1]; }
    const ImportedImage& current() const { return slots_[current_]; }
    // The owned image holding last frame's result (after end_frame: what the frame just wrote).
    const vk::Image& previous_image() const { return images_[current_ ^ 1]; }
    uint64_t memory_bytes() const { return images_[0].memory_bytes() + images_[1].memory_bytes(); }

private:
    ImportedImage slots_[2];
    vk::Image images_[2];
    int current_ = 0;
    Handles handles_;
};

}  // namespace render::graph
