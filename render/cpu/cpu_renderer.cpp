#include "render/cpu/cpu_renderer.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <optional>

#include "render/cpu/bias_compensation.h"
#include "render/cpu/cpu_interleave.h"
#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "render/cpu/cpu_many_lights.h"
#include "render/lgh/many_lights.h"
#include "render/cpu/cpu_temporal.h"
#include "render/passes/interleave.h"
#include "render/passes/lgh_shadow.h"
#include "render/passes/temporal.h"
#include "render/cpu/heightfield_cpu.h"
#include "render/cpu/lgh_build.h"
#include "render/cpu/path_tracer.h"
#include "render/cpu/ray_scene.h"
#include "render/nonfinite_scan.h"

namespace render::cpu {
namespace {

class StageClock {
public:
    explicit StageClock(FrameOutputs& out, std::string name) : out_(out), name_(std::move(name)),
                                                                start_(std::chrono::steady_clock::now()) {}
    ~StageClock() {
        const auto end = std::chrono::steady_clock::now();
        out_.passes.push_back({name_, std::chrono::duration<double, std::milli>(end - start_).count()});
    }

private:
    FrameOutputs& out_;
    std::string name_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace

CpuRenderer::CpuRenderer() = default;
CpuRenderer::~CpuRenderer() = default;

rt::Status CpuRenderer::update_scene(const FrameSnapshot& snap) {
    GL_TRY(geometry_.update(snap));
    if (geometry_.scene().version() == scene_version_ && rays_) return {};
    if (!rays_) {
        GL_TRY_ASSIGN(rays_, RayScene::create(geometry_.scene()));
    } else {
        GL_TRY(rays_->update(geometry_.scene()));
    }
    scene_version_ = geometry_.scene().version();
    return {};
}

rt::Result<FrameOutputs> CpuRenderer::render(const FrameSnapshot& snap, const FrameRequest& request,
                                             const StageInputs& inputs) {
    FrameOutputs out;
    out.timing_source = "host clock per stage (CPU mirror)";
    {
        StageClock c(out, "scene-update");
        GL_TRY(update_scene(snap));
    }
    if (snap.gi() == "pathtrace") {
        StageClock c(out, "pathtrace");
        PathTraceOptions opt = path_trace_options(snap);
        opt.progress = request.progress;
        GL_TRY_ASSIGN(out.final, path_trace_cached(snap, *rays_, opt, request.reference_cache));
        if (request.want("final")) out.images["final"] = out.final;
        out.counters["spp"] = opt.spp;
        return out;
    }
    GBufferImages own;
    const GBufferImages* g = inputs.gbuffer;
    if (!g) {
        StageClock c(out, "gbuffer");
        own = cpu_gbuffer(snap, *rays_);
        g = &own;
    }
    rt::Image direct;
    {
        StageClock c(out, "direct");
        direct = cpu_direct(snap, *g, rays_.get());
    }
    std::vector<const rt::Image*> terms{&direct};
    // Many point lights through their own isotropic hierarchy, as on the GPU path (render/cpu/cpu_many_lights.h).
    ManyLightsCpu many;
    if (!lgh::many_light_members(snap).empty()) {
        StageClock c(out, "many-lights");
        GL_TRY_ASSIGN(many, cpu_many_lights(snap, *g, *rays_, inputs.many_lgh_header, inputs.many_lgh_lights));
    }
    if (many.members > 0) {
        terms.push_back(&many.direct);
        out.counters["many.members"] = many.members;
        out.counters["many.levels"] = many.header.levels;
        out.counters["many.grid_lights"] = double(many.lights.size());
        if (request.want("many.unshadowed")) out.images["many.unshadowed"] = many.unshadowed;
        if (request.want("many.direct")) out.images["many.direct"] = many.direct;
        if (!many.s.rgba.empty() && request.want("many.shadow.s")) out.images["many.shadow.s"] = many.s;
        if (!many.u.rgba.empty() && request.want("many.shadow.u")) out.images["many.shadow.u"] = many.u;
    }

    // VPLs and the indirect light, as on the GPU path.
    const std::string gi = snap.gi();
    rt::Image indirect, unshadowed, compensation;
    const std::vector<shared::Vpl>* vpls = inputs.vpls;
    bool vpls_regenerated = false;   // the lights changed: the mirror of the GPU's LGH rebuild
    bool temporal_ran = false;
    if ((gi == "ir" || gi == "lgh" || inputs.vpls) && !snap.emitters.empty()) {
        if (!vpls) {
            StageClock c(out, "vpl-generate");
            const long long count_setting = snap.settings.integer("vpl.count"), seed = snap.settings.integer("seed");
            if (vpl_geometry_ != snap.geometry_version || vpl_emitters_ != snap.emitter_version ||
                vpl_count_setting_ != count_setting || vpl_seed_ != seed) {
                GL_TRY_ASSIGN(VplPlan plan, plan_vpl_paths(snap));
                vpls_ = cpu_generate_vpls(snap, plan, *rays_, &vpl_overflow_);
                vpls_regenerated = true;
                vpl_geometry_ = snap.geometry_version;
                vpl_emitters_ = snap.emitter_version;
                vpl_count_setting_ = count_setting;
                vpl_seed_ = seed;
            } else {
                out.imported.push_back("vpls");
            }
            vpls = &vpls_;
        }
        out.counters["vpl.count"] = double(vpls->size());
        out.counters["vpl.overflow"] = inputs.vpls ? 0.0 : double(vpl_overflow_);
        if (request.want("vpls")) {
            StageBuffer sb;
            sb.count = vpls->size();
            sb.bytes.resize(vpls->size() * sizeof(shared::Vpl));
            std::memcpy(sb.bytes.data(), vpls->data(), sb.bytes.size());
            out.buffers["vpls"] = std::move(sb);
        }
        if (gi == "ir") {
            StageClock c(out, "ir");
            indirect = cpu_ir(snap, *g, *vpls, rays_.get(), snap.settings.boolean("lgh.shadows"));
            terms.push_back(&indirect);
        }
        if (gi == "lgh") {
            shared::LghHeader header{};
            std::vector<shared::GridLight> own;
            const std::vector<shared::GridLight>* lights = inputs.lgh_lights;
            if (inputs.lgh_header && lights) {
                header = *inputs.lgh_header;
            } else {
                StageClock c(out, "lgh-build");
                GL_TRY_ASSIGN(const lgh::LghParams lp, lgh::params_from_settings(snap.settings, snap.scene_radius));
                CpuLghOptions o;
                o.accumulation = lp.accumulation;
                o.min_root_size = lp.min_root_size;
                o.chunk = lp.chunk;
                GL_TRY_ASSIGN(CpuLgh built, build_lgh_cpu(*vpls, o));
                header = built.header;
                own = std::move(built.lights);
                lights = &own;
            }
            out.counters["lgh.levels"] = header.levels;
            out.counters["lgh.lights"] = double(lights->size());
            StageClock c(out, "lgh-splat");
            const passes::SplatOptions so = passes::splat_options(snap);   // the GPU's settings, read once
            const shared::SplatParams sp = splat_params(header, so.alpha, so.min_level, so.eps);
            // Interleaved sampling (n > 1): splat, selection and shadow rays on the de-interleaved G-buffer, then
            // re-interleaved and filtered, as on the GPU.
            const shared::InterleaveLayout il = shared::interleave_layout(
                uint32_t(snap.settings.integer("interleave")), uint32_t(snap.width), uint32_t(snap.height));
            const bool tiled = il.n > 1;
            const GBufferImages tg = tiled ? cpu_deinterleave(*g, il) : GBufferImages{};
            const GBufferImages& sg = tiled ? tg : *g;
            const shared::InterleaveLayout* ilp = tiled ? &il : nullptr;
            const passes::InterleaveFilterOptions fo = passes::interleave_filter_options(snap);
            indirect = cpu_lgh_splat(sg, *lights, *vpls, sp, nullptr, ilp);
            if (tiled) {
                indirect = cpu_reinterleave(indirect, il);
                if (request.want("interleave.splat")) out.images["interleave.splat"] = indirect;
            }
            if (so.shadow_samples > 0) {   // lgh.shadows
                const shared::ShadowParams shp = passes::shadow_params(so);
                StageClock cs(out, "shadow");
                const ShadowSelection sel = cpu_shadow_select(sg, *lights, sp, shp, ilp);
                ShadowTrace su = cpu_shadow_trace(sg, *lights, sel, sp, shp, *rays_, snap.ray_epsilon, ilp);
                if (tiled) {
                    su.s = cpu_reinterleave(su.s, il);
                    su.u = cpu_reinterleave(su.u, il);
                    std::vector<rt::Image> f =
                        cpu_interleave_filter(*g, {&indirect, &su.s, &su.u}, fo.depth_threshold, fo.normal_threshold);
                    indirect = std::move(f[0]);
                    su.s = std::move(f[1]);
                    su.u = std::move(f[2]);
                }
                unshadowed = indirect;
                if (request.want("shadow.s")) out.images["shadow.s"] = su.s;
                if (request.want("shadow.u")) out.images["shadow.u"] = su.u;
                const passes::TemporalOptions to = passes::temporal_options(snap);
                std::optional<TemporalHistoryCpu> next;
                shared::TemporalParams tp = to.params;
                if (to.enabled) {
                    StageClock ct(out, "temporal");
                    if (!temporal_) temporal_ = std::make_unique<TemporalHistoryCpu>();
                    tp.lights_changed = vpls_regenerated && snap.changed.emitters ? 1u : 0u;
                    next = cpu_temporal(*g, snap.camera.view_proj, indirect, su, *temporal_, tp);
                    if (request.want("temporal.s")) out.images["temporal.s"] = su.s;
                    if (request.want("temporal.u")) out.images["temporal.u"] = su.u;
                    if (request.want("temporal.state")) out.images["temporal.state"] = next->state;
                    temporal_ran = true;
                }
                indirect = cpu_shadow_denoise(*g, unshadowed, su, passes::k_shadow_denoise_steps);
                if (next && to.indirect) {   // temporal.indirect: the final indirect is accumulated too
                    StageClock ct(out, "temporal-indirect");
                    if (request.want("indirect.denoised")) out.images["indirect.denoised"] = indirect;
                    cpu_temporal_indirect(*g, indirect, *temporal_, *next, tp);
                    if (request.want("temporal.indirect")) out.images["temporal.indirect"] = indirect;
                }
                if (next) *temporal_ = std::move(*next);
            } else if (tiled) {
                indirect = std::move(cpu_interleave_filter(*g, {&indirect}, fo.depth_threshold, fo.normal_threshold)[0]);
            }
            terms.push_back(&indirect);
        }
        if ((gi == "ir" || gi == "lgh") && snap.settings.boolean("ir.bias_compensation")) {
            StageClock c(out, "bias-compensation");
            GL_TRY_ASSIGN(Compensation comp,
                          cpu_bias_compensation(snap, *g, *vpls, *rays_, compensation_options(snap)));
            compensation = std::move(comp.radiance);
            terms.push_back(&compensation);
            if (request.want("compensation.removed")) out.images["compensation.removed"] = std::move(comp.removed);
            out.counters["compensation.gathers"] = double(comp.gathers);
            out.counters["compensation.rays"] = double(comp.rays);
        }
    }

    if (!temporal_ran && temporal_) temporal_->valid = false;   // a frame without the filter: the next starts again

    HeightfieldCpu terrain;  // height-field GI on terrain pixels (issue H1); zero images without terrain
    if (!snap.terrains.empty()) {
        StageClock c(out, "heightfield");
        terrain = cpu_heightfield(snap, *g);
        terms.push_back(&terrain.gi);
    }
    {
        StageClock c(out, "compose");
        out.final = rt::Image(snap.width, snap.height);
        for (size_t i = 0; i < out.final.rgba.size(); i += 4) {
            for (int k = 0; k < 3; ++k) {
                float v = g->emission.rgba[i + k];
                for (const rt::Image* t : terms)
                    if (!t->rgba.empty()) v += t->rgba[i + k];
                out.final.rgba[i + k] = std::isfinite(v) ? v : 0.0f;
            }
            out.final.rgba[i + 3] = 1.0f;
        }
    }
    auto keep = [&](const char* name, const rt::Image& im) {
        if (request.want(name)) out.images[name] = im;
    };
    keep("gbuffer.ids", g->ids);
    keep("gbuffer.position", g->position);
    keep("gbuffer.normal", g->normal);
    keep("gbuffer.albedo", g->albedo);
    keep("gbuffer.emission", g->emission);
    keep("gbuffer.motion", g->motion);
    keep("direct", direct);
    if (!indirect.rgba.empty()) keep("indirect", indirect);
    if (!compensation.rgba.empty()) keep("compensation", compensation);
    if (gi == "lgh" && !indirect.rgba.empty()) keep("indirect.unshadowed", unshadowed.rgba.empty() ? indirect : unshadowed);
    if (!snap.terrains.empty()) {
        keep("terrain.gi", terrain.gi);
        keep("terrain.sky", terrain.sky);
        keep("terrain.indirect", terrain.indirect);
        if (!terrain.key.rgba.empty()) keep("terrain.key", terrain.key);
    }
    keep("final", out.final);
    if (snap.settings.boolean("debug.nonfinite")) {
        // The mirror's stages in the order it computed them.
        std::vector<StageImage> stages = {{"gbuffer.position", "cpu gbuffer", &g->position},
                                          {"gbuffer.normal", "cpu gbuffer", &g->normal},
                                          {"gbuffer.albedo", "cpu gbuffer", &g->albedo},
                                          {"gbuffer.emission", "cpu gbuffer", &g->emission},
                                          {"gbuffer.motion", "cpu gbuffer", &g->motion},
                                          {"direct", "cpu direct", &direct}};
        if (!unshadowed.rgba.empty()) stages.push_back({"indirect.unshadowed", "cpu lgh-splat", &unshadowed});
        if (!indirect.rgba.empty()) stages.push_back({"indirect", rt::str("cpu ", gi), &indirect});
        if (!compensation.rgba.empty()) stages.push_back({"compensation", "cpu bias-compensation", &compensation});
        if (!snap.terrains.empty()) stages.push_back({"terrain.gi", "cpu heightfield", &terrain.gi});
        stages.push_back({"final", "cpu compose", &out.final});
        GL_TRY(first_non_finite(stages));
    }
    out.counters["triangles.dropped"] = geometry_.degenerate_dropped();
    return out;
}

}  // namespace render::cpu
