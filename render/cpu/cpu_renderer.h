// The CPU mirror (DESIGN.md §2): renders a FrameSnapshot through the same stages as the GPU frame graph, with
// Embree rays and the shared math of shaders/shared/, producing the same named outputs. A stage can take its
// input from the GPU's exported output of the previous stage (StageInputs), so each stage is compared in
// isolation.
#pragma once
#include <memory>

#include "render/frame_outputs.h"
#include "render/scene_geometry.h"
#include "render/snapshot/frame_snapshot.h"
#include "render/vpl_plan.h"
#include "runtime/error.h"
#include "shared/lgh.h"

namespace render::cpu {

class RayScene;

// G-buffer images (the "gbuffer.*" stages) as the stages after it read them.
struct GBufferImages {
    rt::Image ids;        // r = instance + 1 (0 background), g = triangle (as float), for inspection
    rt::Image position, normal, albedo, emission, motion;
};

// The receiver at pixel (x, y) as the stages after the G-buffer read it; `valid` = the pixel shows geometry.
struct GBufferReceiver {
    bool valid = false;
    glm::vec3 position{0.0f}, normal{0.0f}, albedo{0.0f};
};
inline GBufferReceiver gbuffer_receiver(const GBufferImages& g, int x, int y) {
    const float* p = g.position.pixel(x, y);
    if (!(p[3] > 0.0f)) return {};
    const float* n = g.normal.pixel(x, y);
    const float* a = g.albedo.pixel(x, y);
    return {true, glm::vec3(p[0], p[1], p[2]), glm::vec3(n[0], n[1], n[2]), glm::vec3(a[0], a[1], a[2])};
}

// Stage outputs of the GPU path fed to the mirror instead of computing them (each may be empty).
struct StageInputs {
    const GBufferImages* gbuffer = nullptr;
    const std::vector<shared::Vpl>* vpls = nullptr;   // e.g. the GPU's "vpls"
    // The GPU's hierarchy ("lgh.header", "lgh.lights"): the splat mirror then sums the very same grid lights.
    const shared::LghHeader* lgh_header = nullptr;
    const std::vector<shared::GridLight>* lgh_lights = nullptr;
    // The GPU's many-light hierarchy ("many.lgh.header", "many.lgh.lights"), likewise.
    const shared::LghHeader* many_lgh_header = nullptr;
    const std::vector<shared::GridLight>* many_lgh_lights = nullptr;
};

struct TemporalHistoryCpu;

class CpuRenderer {
public:
    CpuRenderer();
    ~CpuRenderer();
    rt::Result<FrameOutputs> render(const FrameSnapshot& snap, const FrameRequest& request,
                                    const StageInputs& inputs = {});
    const RayScene* rays() const { return rays_.get(); }

private:
    rt::Status update_scene(const FrameSnapshot& snap);

    SceneGeometry geometry_;
    std::unique_ptr<RayScene> rays_;
    uint64_t scene_version_ = ~0ull;
    // VPLs kept while their inputs stay the same (the mirror of the GPU's imported VPL buffer).
    std::vector<shared::Vpl> vpls_;
    uint32_t vpl_overflow_ = 0;
    uint64_t vpl_geometry_ = ~0ull, vpl_emitters_ = ~0ull;
    long long vpl_count_setting_ = -1, vpl_seed_ = -1;
    std::unique_ptr<TemporalHistoryCpu> temporal_;   // the temporal filter's history (render/cpu/cpu_temporal.h)
};

// The CPU stages, usable on their own (tests, the error report).
GBufferImages cpu_gbuffer(const FrameSnapshot& snap, const RayScene& rays);
rt::Image cpu_direct(const FrameSnapshot& snap, const GBufferImages& g, const RayScene* rays);
// The VPLs of the plan's light paths, compacted in slot order; `overflow` gets the VPLs beyond the capacity.
std::vector<shared::Vpl> cpu_generate_vpls(const FrameSnapshot& snap, const VplPlan& plan, const RayScene& rays,
                                           uint32_t* overflow = nullptr);
// Brute-force instant radiosity ("indirect"): every VPL at every pixel, with shadow rays when `visibility`.
rt::Image cpu_ir(const FrameSnapshot& snap, const GBufferImages& g, const std::vector<shared::Vpl>& vpls,
                 const RayScene* rays, bool visibility);

}  // namespace render::cpu
