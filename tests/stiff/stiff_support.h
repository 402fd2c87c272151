// Helpers of the stiff and extreme-case suite (issue Q1): frames rendered by the GPU renderer against the
// brute-force VPL reference (gi=ir on the same VPLs), and raw VPL sets built into an LGH on the GPU, splatted by
// the mirror over a receiver plane of our own and compared with the brute-force VPL sum. Every case prints its
// error beside the error of its well-behaved twin (the yardstick) on one "stiff-case" line.
#pragma once
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "render/cpu/cpu_renderer.h"
#include "render/frame_outputs.h"
#include "render/snapshot/frame_snapshot.h"
#include "render/vk/context.h"
#include "runtime/image.h"
#include "runtime/scene/scene.h"
#include "shared/lgh.h"
#include "shared/vpl.h"

namespace stiff {

// ---------------------------------------------------------------------------------------------------------
// Reporting

// Prints "stiff-case <name>: error <e> yardstick <y> (<what>) bound <b>" for the report.
void report(const std::string& name, double error, double yardstick, const std::string& yardstick_what, double bound);

// All values of the image finite.
bool all_finite(const rt::Image& im);
// Sum over pixels of the RGB channels.
double image_sum(const rt::Image& im);
// Largest absolute RGB value.
double image_max_abs(const rt::Image& im);

// ---------------------------------------------------------------------------------------------------------
// Frames

struct Frame {
    render::FrameSnapshot snap;
    render::FrameOutputs out;
    const rt::Image& image(const std::string& name) const { return out.images.at(name); }
};

// The settings every frame case starts from: gi, vpl.count, lgh.alpha = 2 (the accurate blend); the rest are
// the defaults (k = 4 shadow samples, shadows on, lgh.min_level = 1).
rt::Settings frame_settings(const std::string& gi, int vpl_count);

// One frame of `scene` at size x size through the GPU renderer, exporting "gbuffer.ids", "gbuffer.position",
// "indirect" (unless gi=direct) and `extra`. A failure fails the calling test (ADD_FAILURE) and returns an empty frame.
Frame render_frame(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                   const std::vector<std::string>& extra = {});

struct FrameError {
    double relmse = 0.0;     // LGH "indirect" against the IR reference, interior pixels (of `region`)
    // Energy of the LGH build of the frame's own VPLs: max over levels of |Σ intensity − Σ flux| / Σ flux.
    double level_energy_error = 0.0;
    uint32_t vpls = 0;       // VPLs of the frame
    std::string lgh_summary; // the frame's LGH header counts, for failure messages
    Frame lgh, ir;
};

// relmse (DESIGN.md §12) over the pixels where mask != 0, with b̄ the reference's mean over those pixels too
// (the library's relmse takes b̄ over the whole image, which hides a dim region next to a bright one).
double region_relmse(const rt::Image& test, const rt::Image& ref, const std::vector<uint8_t>& mask);
// The scene rendered with gi=lgh and gi=ir (same VPLs: same emitters, seeds and count) under `settings` (whose
// gi is replaced), compared on the interior pixels (and `region`, 1 byte a pixel, when given).
FrameError lgh_vs_ir(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                     const std::vector<uint8_t>* region = nullptr);

// Max over levels of |Σ luminance(intensity) − Σ luminance(flux)| / Σ luminance(flux) of the valid VPLs.
double level_energy_error(const shared::LghHeader& h, const std::vector<shared::GridLight>& lights,
                          const std::vector<shared::Vpl>& vpls);

// Cornell with the suite's frame settings (the well-behaved scene of most frame cases), computed once per binary.
const FrameError& cornell_yardstick(render::vk::Context& ctx);
constexpr int k_frame_size = 32;
constexpr int k_frame_vpls = 3000;

// A spot light at `pos` aimed at `target` that emits VPLs.
ecs::Entity add_spot(rt::Scene& s, glm::vec3 pos, glm::vec3 target, glm::vec3 intensity, float inner, float outer,
                     uint32_t paths, uint32_t bounces);
ecs::Entity add_point(rt::Scene& s, glm::vec3 pos, glm::vec3 intensity, uint32_t paths, uint32_t bounces);

// ---------------------------------------------------------------------------------------------------------
// Raw VPL sets

// A receiver plane y = 0 over [-extent, extent]^2 seen straight from above, size x size pixels, normal +y,
// albedo 0.5 (the G-buffer the mirror's splat reads).
render::cpu::GBufferImages receiver_plane(int size, float extent);

struct VplSplat {
    shared::LghHeader header{};
    std::vector<shared::GridLight> lights;
    rt::Image lgh, reference;
    double relmse = 0.0;
    double max_level_energy_error = 0.0;   // max over levels of |Σ intensity − Σ flux| / Σ flux (luminance)
};

struct VplSplatOptions {
    float alpha = 1.0f;
    uint32_t min_level = 1;
    float eps = 0.015f;           // the G-term bound ε (0.01 × the radius of the receiver scene)
    float min_root_size = 1e-3f;
    // Reference: the brute-force sum over `vpls` (empty: over `reference_vpls`, e.g. one VPL that carries the
    // flux of a million coincident ones).
    std::vector<shared::Vpl> reference_vpls;
};

// Builds the LGH of `vpls` on the GPU (LghRunner), splats it with the mirror over `g` and compares with the
// brute-force VPL sum under the same ε.
VplSplat splat_vpls(render::vk::Context& ctx, const std::vector<shared::Vpl>& vpls,
                    const render::cpu::GBufferImages& g, const VplSplatOptions& options);

shared::Vpl make_vpl(glm::vec3 p, glm::vec3 n, glm::vec3 flux, uint32_t slot = 0);
// `n` VPLs at uniform random positions in [lo, hi] with normals in the lower hemisphere (facing the receiver
// plane), total flux `total` (the well-behaved VPL set).
std::vector<shared::Vpl> vpl_cloud(uint32_t n, glm::vec3 lo, glm::vec3 hi, glm::vec3 total, uint32_t seed);

}  // namespace stiff
