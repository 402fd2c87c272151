// Rendering helpers for tests: a scene rendered through extract -> GPU frame graph and/or the CPU mirror,
// and masks that leave out silhouette pixels (where rasterisation and ray casting may see different surfaces).
#pragma once
#include <memory>
#include <cstring>
#include <string>
#include <vector>

#include "render/cpu/cpu_renderer.h"
#include "render/frame_outputs.h"
#include "render/gpu_renderer.h"
#include "render/snapshot/extract.h"
#include "runtime/image.h"
#include "runtime/scene/scene.h"

namespace test {

// A stage buffer of the frame ("vpls", "lgh.lights", "shadow.slots", ...) as an array of T (whole elements).
template <class T>
std::vector<T> buffer_of(const render::FrameOutputs& out, const std::string& name) {
    const render::StageBuffer& b = out.buffers.at(name);
    std::vector<T> v(b.bytes.size() / sizeof(T));
    if (!v.empty()) std::memcpy(v.data(), b.bytes.data(), v.size() * sizeof(T));
    return v;
}

struct RenderSetup {
    int width = 64, height = 64;
    rt::Settings settings;
    uint64_t frame = 0;
};

// Extracts one snapshot of `scene` (fresh extractor: everything counts as changed).
rt::Result<render::FrameSnapshot> snapshot_of(const rt::Scene& scene, const RenderSetup& setup);

// One frame of `scene` at size x size on a fresh GPU renderer of `ctx` (everything counts as changed): its snapshot
// and outputs with the stage outputs `exports`; a failure to extract or render is a test failure.
struct GpuFrame {
    render::FrameSnapshot snap;
    render::FrameOutputs out;
};
GpuFrame render_gpu_frame(render::vk::Context& ctx, const rt::Scene& scene, int width, int height,
                          const rt::Settings& settings, std::vector<std::string> exports = {});

// The G-buffer stage outputs of a GPU frame ("<prefix>position", normal, albedo, motion) as the mirror's input;
// prefix "interleave.gbuffer." for the de-interleaved one.
render::cpu::GBufferImages gbuffer_of(const render::FrameOutputs& o, const std::string& prefix = "gbuffer.");

// The CPU renderer's frame from the same snapshot, fed the GPU frame's G-buffer (position, normal, albedo, motion,
// ids, emission), VPLs and LGH ("lgh.header", "lgh.lights"): those exports must be in `gpu`. Exports `exports`.
rt::Result<render::FrameOutputs> cpu_render_from_gpu(const render::FrameSnapshot& snap, const render::FrameOutputs& gpu,
                                                     std::vector<std::string> exports);

// 1 where the pixel and its 8 neighbours show the same instance in both id images (r = instance + 1), else 0.
std::vector<uint8_t> interior_mask(const rt::Image& ids_a, const rt::Image& ids_b);
// Pixels that show geometry (r > 0) in an id image.
size_t geometry_pixels(const rt::Image& ids);

// relmse (DESIGN.md §12) of `test` against `ref` over the pixels where mask != 0.
double masked_relmse(const rt::Image& test, const rt::Image& ref, const std::vector<uint8_t>& mask);

}  // namespace test
