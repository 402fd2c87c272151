#include "render/gpu_renderer.h"
#include "render/stage_buffer.h"
#include "render/nonfinite_scan.h"
#include "runtime/log.h"

#include <algorithm>
#include <cmath>
#include <set>

#include <cstring>
#include <optional>

#include "render/bvh/gpu_scene.h"
#include "render/gpu/gpu_scene.h"
#include "render/memory_budget.h"
#include "render/graph/vulkan_backend.h"
#include "render/passes/direct.h"
#include "render/passes/gbuffer.h"
#include "render/passes/heightfield.h"
#include "render/passes/interleave.h"
#include "render/passes/ir.h"
#include "render/passes/lgh_shadow.h"
#include "render/passes/lgh_splat.h"
#include "render/passes/many_lights.h"
#include "render/lgh/many_lights.h"
#include "render/lgh/stats.h"
#include "render/lgh/update.h"
#include "render/passes/vpl.h"
#include "render/passes/pass_env.h"
#include "render/passes/pipeline_cache.h"
#include "render/passes/post.h"
#include "render/passes/temporal.h"
#include "render/scene_geometry.h"
#include "render/vk/buffer.h"
#include "render/vk/context.h"
#include "render/vk/memory.h"
#include "render/vpl_plan.h"

namespace render {

namespace {

// Counters the passes write on the GPU (read back after the frame).
struct GpuCounters {
    uint32_t direct_bound_hits;   // rays the traversal's iteration bound ended (should stay 0)
    uint32_t pad[3];
};

// Converts a downloaded image to linear RGBA float.
rt::Image to_image(const std::vector<uint8_t>& bytes, VkFormat format, uint32_t w, uint32_t h) {
    rt::Image im(static_cast<int>(w), static_cast<int>(h));
    const size_t n = size_t(w) * h;
    switch (format) {
    case VK_FORMAT_R32G32B32A32_SFLOAT: std::memcpy(im.rgba.data(), bytes.data(), n * 16); break;
    case VK_FORMAT_R32G32B32A32_UINT:   // as numbers (bit patterns of floats stay meaningless here)
        for (size_t i = 0; i < n * 4; ++i) {
            uint32_t v;
            std::memcpy(&v, bytes.data() + i * 4, 4);
            im.rgba[i] = float(v);
        }
        break;
    case VK_FORMAT_R32G32_UINT:
        for (size_t i = 0; i < n; ++i) {
            uint32_t v[2];
            std::memcpy(v, bytes.data() + i * 8, 8);
            im.rgba[i * 4 + 0] = float(v[0]);
            im.rgba[i * 4 + 1] = float(v[1]);
            im.rgba[i * 4 + 3] = 1.0f;
        }
        break;
    case VK_FORMAT_D32_SFLOAT:
        for (size_t i = 0; i < n; ++i) {
            float d;
            std::memcpy(&d, bytes.data() + i * 4, 4);
            im.rgba[i * 4 + 0] = im.rgba[i * 4 + 1] = im.rgba[i * 4 + 2] = d;
            im.rgba[i * 4 + 3] = 1.0f;
        }
        break;
    case VK_FORMAT_R8G8B8A8_UNORM:
        for (size_t i = 0; i < n * 4; ++i) im.rgba[i] = float(bytes[i]) / 255.0f;
        break;
    default: break;
    }
    return im;
}

}  // namespace

struct GpuRenderer::Impl {
    vk::Context& ctx;
    passes::PipelineCache pipelines;
    graph::VulkanBackend backend;
    GpuScene scene;
    SceneGeometry geometry;
    bvh::GpuScene bvh;
    bool bvh_ready = false;
    vk::Buffer counters;
    passes::VplStorage vpl_storage;
    lgh::LghStorage lgh_storage;
    lgh::LghParams lgh_params;          // of the hierarchy in lgh_storage
    // The dynamic update (setting lgh.update, render/lgh/update.h): its state (with the update grid of the hierarchy
    // in lgh_storage, if it is on one), and a rebuild forced by a void update.
    lgh::LghUpdateState lgh_update_state;
    bool force_lgh_rebuild = false;
    uint32_t lgh_voided = 0;   // void updates of the frame being rendered (counter lgh.update.voided)
    uint32_t frame_regenerated = 0;   // emitters traced again for the frame being rendered
    passes::HeightfieldCache terrain;   // height-field GI state across frames (issue H1)
    passes::TemporalHistory temporal;   // the temporal filter's history (issue L6)
    passes::ManyLightStorage many_lights;   // many direct lights through their own LGH (issue 18)
    TransientSizes transient_sizes;         // the memory budget's sizes of transient slots (render/memory_budget.h)

    explicit Impl(vk::Context& c) : ctx(c), pipelines(c), backend(c), scene(c) {}

    rt::Status update(const FrameSnapshot& snap) {
        GL_TRY(scene.update(snap));
        GL_TRY(geometry.update(snap));
        if (!bvh_ready) {
            GL_TRY_ASSIGN(bvh, bvh::GpuScene::create(ctx, geometry.scene()));
            bvh_ready = true;
        } else {
            GL_TRY(bvh.update(ctx, geometry.scene()));
        }
        if (!counters) {
            GL_TRY_ASSIGN(counters, vk::Buffer::create(ctx, {sizeof(GpuCounters), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                                             vk::MemoryUsage::gpu, "counters"}));
        }
        const GpuCounters zero{};
        GL_TRY(vk::upload(ctx, counters, &zero, sizeof(zero)));
        return {};
    }

    // The LGH of this frame's VPLs: rebuilt when they were regenerated, the build settings changed or the
    // storage holds none; updated in place (lgh.update) when only some emitters' VPLs were traced again; otherwise
    // imported as the last build left it.
    rt::Result<lgh::LghHandles> lgh_for(graph::FrameGraph& g, passes::PassEnv& env, const passes::VplHandles& v,
                                        const lgh::LghParams& params, bool update_mode) {
        const bool same = lgh_storage.built() && params == lgh_params && lgh_storage.capacity().vpls >= v.capacity &&
                          !force_lgh_rebuild && (!update_mode || lgh_update_state.has_grid());
        if (!v.generated && same) return lgh::import_lgh(g, lgh_storage);
        if (update_mode && v.partial && same) {
            lgh::LghUpdateInput in;
            in.removed = {v.removed, 0, v.changed_slots};
            in.added = {v.added, 0, v.changed_slots};
            in.paired = true;   // new slot i replaces old slot i
            in.count = v.count;
            in.count_capacity = v.capacity;
            GL_TRY_ASSIGN(lgh::LghHandles h, lgh::add_lgh_update(g, lgh::LghEnv{ctx, pipelines}, in, lgh_storage,
                                                                 lgh_update_state, params));
            h.updated = true;
            return h;
        }
        if (!lgh_storage.holds(v.capacity, params.accumulation))
            GL_TRY(lgh_storage.reserve(ctx, lgh::estimate_capacity(v.capacity, params.accumulation)));
        lgh::LghInput in;
        in.vpls = v.vpls;
        in.count = v.count;
        in.capacity = v.capacity;
        if (update_mode) in.grid.mode = lgh::LghGrid::Mode::update;
        GL_TRY_ASSIGN(lgh::LghHandles h, lgh::add_lgh_build(g, env, in, lgh_storage, params));
        if (update_mode) {
            GL_TRY(lgh_update_state.reserve(ctx, lgh_storage.capacity()));
            GL_TRY(lgh::add_lgh_update_counts(g, lgh::LghEnv{ctx, pipelines}, in, lgh_storage, h, lgh_update_state));
        }
        return h;
    }

    bool count_overdraw = false;   // this frame counts the splat's fragments (FrameRequest::stats)

    // The memory budget (render/memory_budget.h). The storages the settings size, as they hold now:
    MemoryEstimate held_storage() const {
        MemoryEstimate e;
        e.add("vpls", vpl_storage.memory_bytes());
        e.add("lgh", lgh_storage.memory_bytes());
        e.add("many_lights", passes::many_light_memory_bytes(many_lights));
        e.add("temporal_history", temporal.memory_bytes());
        e.add("lgh_update", lgh_update_state.bytes() + vpl_storage.slots().size() + vpl_storage.flags().size());
        return e;
    }
    // ... and as this frame will reserve them, following build()'s choices (nothing allocated).
    rt::Result<MemoryEstimate> planned_storage(const FrameSnapshot& snap) {
        MemoryEstimate e;
        const std::string gi = snap.gi();
        const bool vpls = (gi == "ir" || gi == "lgh") && !snap.emitters.empty();
        uint64_t vpl_bytes = vpl_storage.memory_bytes(), lgh_bytes = lgh_storage.memory_bytes();
        uint64_t temporal_bytes = temporal.memory_bytes();
        lgh::LghParams params;
        GL_TRY_ASSIGN(params, lgh::params_from_settings(snap.settings, snap.scene_radius));
        if (vpls) {
            GL_TRY_ASSIGN(const VplPlan plan, plan_vpl_paths(snap));
            GL_TRY_ASSIGN(vpl_bytes, vpl_storage.memory_bytes_after(ctx, plan.capacity, plan.emitters.size()));
            const uint32_t capacity = vpl_storage.capacity_after(plan.capacity);
            if (gi == "lgh" && !lgh_storage.holds(capacity, params.accumulation)) {
                GL_TRY_ASSIGN(lgh_bytes, lgh_storage.memory_bytes_after(ctx, lgh::estimate_capacity(capacity, params.accumulation)));
            }
            const passes::TemporalOptions to = passes::temporal_options(snap);
            if (gi == "lgh" && to.enabled && passes::splat_options(snap).shadow_samples > 0) {
                GL_TRY_ASSIGN(temporal_bytes, temporal.memory_bytes_after(ctx, uint32_t(snap.width), uint32_t(snap.height),
                                                                          to.indirect));
            }
        }
        uint64_t many_bytes = passes::many_light_memory_bytes(many_lights);
        const lgh::ManyLights many = lgh::many_light_members(snap);
        if (!many.empty()) {
            GL_TRY_ASSIGN(many_bytes, passes::many_light_memory_after(ctx, many_lights, uint32_t(many.members.size()),
                                                                      params.accumulation));
        }
        e.add("vpls", vpl_bytes);
        e.add("lgh", lgh_bytes);
        e.add("many_lights", many_bytes);
        e.add("temporal_history", temporal_bytes);
        e.add("lgh_update", lgh_update_state.bytes() + vpl_storage.slots().size() + vpl_storage.flags().size());
        return e;
    }
    // Everything else the allocator holds (scene, BVH, counters, terrain): used bytes less the pooled transients
    // and the storages above.
    uint64_t other_resident() const {
        const uint64_t used = ctx.allocator().stats().used_bytes;
        const uint64_t known = backend.pool().memory_bytes() + held_storage().total();
        return used > known ? used - known : 0;
    }

    // The frame's graph: which passes exist is decided from the snapshot.
    struct Frame {
        std::map<std::string, graph::ImageHandle> images;
        graph::BufferHandle counters;
        std::optional<passes::VplHandles> vpls;
        passes::VplInputs vpl_inputs;
        std::optional<lgh::LghHandles> lgh;
        lgh::LghParams lgh_params;
        bool update_mode = false;            // lgh.update: persistent slots, update grid
        std::vector<std::string> vpl_keys;   // the emitters' keys the generated VPLs are traced from
        uint32_t regenerated_emitters = 0;
        std::optional<graph::BufferHandle> shadow_slots;   // "shadow.slots": uint64 per pixel and sub-sample
        uint32_t shadow_samples = 0;
        std::optional<passes::ManyLightFrame> many;   // the many-light members' passes, when there are members
        bool temporal = false;            // the temporal pass runs (its history is written)
        bool temporal_indirect = false;   // and the temporal-indirect pass (temporal.indirect)
        // Whether `h` is one of the imported history images (read from its owner after the frame, never exported).
        std::optional<std::string> history_name(graph::ImageHandle h) const {
            for (const char* t : {"temporal.s", "temporal.u", "temporal.state", "temporal.indirect"}) {
                auto it = images.find(t);
                if (it != images.end() && it->second.index == h.index) return std::string(t);
            }
            return std::nullopt;
        }
    };
    rt::Result<Frame> build(graph::FrameGraph& g, const FrameSnapshot& snap) {
        passes::PassEnv env{ctx, pipelines, snap, scene, &bvh, geometry.scene().width(), {}};
        env.h = passes::import_scene(g, scene, &bvh);
        Frame f;
        f.counters = passes::import_buffer(g, "counters", counters);

        GL_TRY_ASSIGN(passes::GBuffer gb, passes::add_gbuffer(g, env));
        f.images["gbuffer.ids"] = gb.ids;
        f.images["gbuffer.depth"] = gb.depth;
        f.images["gbuffer.position"] = gb.position;
        f.images["gbuffer.normal"] = gb.normal;
        f.images["gbuffer.albedo"] = gb.albedo;
        f.images["gbuffer.emission"] = gb.emission;
        f.images["gbuffer.motion"] = gb.motion;

        // The lighting terms this frame has, summed by compose.
        std::vector<graph::ImageHandle> terms;
        if (!snap.lights.empty()) {
            GL_TRY_ASSIGN(graph::ImageHandle direct, passes::add_direct(g, env, gb, f.counters));
            f.images["direct"] = direct;
            terms.push_back(direct);
        }
        // Many point lights through their own isotropic hierarchy (render/passes/many_lights.h): only when the
        // frame has many-light members; the direct pass leaves them out.
        const lgh::ManyLights many = lgh::many_light_members(snap);
        if (!many.empty()) {
            GL_TRY_ASSIGN(passes::ManyLightFrame mf, passes::add_many_lights(g, env, gb, many_lights, many, f.counters,
                                                                                  count_overdraw));
            f.images["many.unshadowed"] = mf.splat.indirect;
            if (mf.splat.overdraw.valid()) f.images["many.lgh.overdraw"] = mf.splat.overdraw;
            if (mf.shadow) {
                f.images["many.shadow.s"] = mf.shadow->s;
                f.images["many.shadow.u"] = mf.shadow->u;
            }
            f.images["many.direct"] = mf.direct;
            terms.push_back(mf.direct);
            f.many = std::move(mf);
        }

        // Indirect light from VPLs: only for a GI mode that uses them and a scene with emitters.
        const std::string gi = snap.gi();
        if (gi == "pathtrace") return rt::Error{"gi=pathtrace is the CPU path tracer: use --backend cpu"};
        if ((gi == "ir" || gi == "lgh") && snap.settings.boolean("ir.bias_compensation"))
            return rt::Error{"ir.bias_compensation is built on the CPU path only (Embree gather rays): use --backend cpu"};
        if ((gi == "ir" || gi == "lgh") && !snap.emitters.empty()) {
            GL_TRY_ASSIGN(VplPlan plan, plan_vpl_paths(snap));
            GL_TRY(vpl_storage.reserve(ctx, plan.capacity));
            f.vpl_inputs = passes::vpl_inputs_of(snap);
            bool regenerate = !(vpl_storage.inputs == f.vpl_inputs) && plan.paths > 0;
            if (plan.paths == 0 && !(vpl_storage.inputs == f.vpl_inputs)) GL_TRY(vpl_storage.set_empty(ctx, f.vpl_inputs));
            // The dynamic update keeps the uncompacted slots, so that only the emitters that changed are traced
            // again (every slot must reach the compacted buffer: no capacity clamp).
            f.update_mode = gi == "lgh" && snap.settings.boolean("lgh.update") && plan.capacity >= plan.slots;
            std::optional<std::vector<uint32_t>> only;
            if (f.update_mode) {
                GL_TRY(vpl_storage.reserve_slots(ctx, plan.slots));
                // Slots just allocated (or never traced into): every emitter is traced, even with the VPL inputs
                // unchanged (lgh.update switched on), so that later partial traces start from what they hold.
                if (vpl_storage.emitter_keys.size() != plan.emitters.size()) regenerate = plan.paths > 0;
                f.vpl_keys = passes::emitter_keys_of(plan, snap);
                const passes::VplInputs& was = vpl_storage.inputs;
                if (regenerate && was.geometry_version == f.vpl_inputs.geometry_version &&
                    was.vpl_count == f.vpl_inputs.vpl_count && was.seed == f.vpl_inputs.seed)
                    only = passes::changed_emitters(f.vpl_keys, vpl_storage);
                if (only && only->empty()) {   // no emitter's light changed (another light did): nothing to trace
                    regenerate = false;
                    vpl_storage.inputs = f.vpl_inputs;
                    only.reset();
                }
            } else if (vpl_storage.has_slots()) {
                vpl_storage.release_slots();
            }
            GL_TRY_ASSIGN(f.vpls, passes::add_vpls(g, env, plan, vpl_storage, regenerate, f.counters,
                                                   only ? &*only : nullptr));
            f.regenerated_emitters = !regenerate ? 0u : only ? uint32_t(only->size()) : uint32_t(plan.emitters.size());
            // The real count is known on the host from the frame that generated the VPLs; during that frame
            // the passes loop up to the capacity and stop at the count the GPU wrote.
            const uint32_t bound = vpl_storage.host_count_known && !regenerate ? vpl_storage.host_count : plan.capacity;
            if (gi == "ir") {
                GL_TRY_ASSIGN(graph::ImageHandle indirect, passes::add_ir(g, env, gb, *f.vpls, bound,
                                                                          snap.settings.boolean("lgh.shadows"), f.counters));
                f.images["indirect"] = indirect;
                terms.push_back(indirect);
            }
            if (gi == "lgh") {
                GL_TRY_ASSIGN(f.lgh_params, lgh::params_from_settings(snap.settings, snap.scene_radius));
                GL_TRY_ASSIGN(f.lgh, lgh_for(g, env, *f.vpls, f.lgh_params, f.update_mode));
                passes::SplatOptions so = passes::splat_options(snap);
                so.count = count_overdraw;
                // Interleaved sampling (n > 1): the splat and the shadow trace run on the de-interleaved G-buffer;
                // their results are re-interleaved and filtered before the ratio denoise.
                const shared::InterleaveLayout il = passes::interleave_layout(so, g.output_width(), g.output_height());
                const bool tiled = il.n > 1;
                passes::GBuffer tgb = gb;
                if (tiled) {
                    GL_TRY_ASSIGN(tgb, passes::add_deinterleave(g, env, gb, il));
                    f.images["interleave.gbuffer.position"] = tgb.position;
                    f.images["interleave.gbuffer.normal"] = tgb.normal;
                    f.images["interleave.gbuffer.albedo"] = tgb.albedo;
                    f.images["interleave.gbuffer.motion"] = tgb.motion;
                }
                GL_TRY_ASSIGN(passes::SplatOutputs sp, passes::add_lgh_splat(g, env, tgb, *f.lgh, *f.vpls, so));
                if (sp.overdraw.valid() && !tiled) f.images["lgh.overdraw"] = sp.overdraw;
                if (sp.overdraw.valid() && tiled) {   // counted per de-interleaved pixel: back in screen order
                    GL_TRY_ASSIGN(const std::vector<graph::ImageHandle> od,
                                  passes::add_reinterleave(g, env, il, {sp.overdraw}, {"lgh.overdraw"},
                                                           "interleave-merge-overdraw"));
                    f.images["lgh.overdraw"] = od[0];
                }
                graph::ImageHandle unshadowed = sp.indirect;
                std::optional<passes::ShadowImages> su;
                if (so.shadow_samples > 0) {
                    GL_TRY_ASSIGN(su, passes::add_shadow_trace(g, env, tgb, *f.lgh, sp, so, f.counters));
                    for (size_t t = 0; t < sp.sums.size(); ++t) f.images[rt::str("shadow.sums.", t)] = sp.sums[t];
                    f.shadow_slots = sp.slots;
                    f.shadow_samples = so.shadow_samples;
                }
                if (tiled) {
                    f.images["interleave.tiles.splat"] = sp.indirect;
                    std::vector<graph::ImageHandle> tiles = {sp.indirect};
                    std::vector<std::string> merged = {"interleave.splat"}, filtered = {"indirect.unshadowed"};
                    if (su) {
                        f.images["interleave.tiles.s"] = su->s;
                        f.images["interleave.tiles.u"] = su->u;
                        tiles.insert(tiles.end(), {su->s, su->u});
                        merged.insert(merged.end(), {"interleave.s", "interleave.u"});
                        filtered.insert(filtered.end(), {"shadow.s", "shadow.u"});
                    }
                    GL_TRY_ASSIGN(const std::vector<graph::ImageHandle> m, passes::add_reinterleave(g, env, il, tiles, merged));
                    for (size_t i = 0; i < m.size(); ++i) f.images[merged[i]] = m[i];
                    GL_TRY_ASSIGN(const std::vector<graph::ImageHandle> fl,
                                  passes::add_interleave_filter(g, env, gb, m, filtered,
                                                                passes::interleave_filter_options(snap)));
                    unshadowed = fl[0];
                    if (su) su = passes::ShadowImages{fl[1], fl[2]};
                }
                f.images["indirect.unshadowed"] = unshadowed;
                graph::ImageHandle indirect = unshadowed;
                if (su) {
                    f.images["shadow.s"] = su->s;
                    f.images["shadow.u"] = su->u;
                }
                // Temporal filtering of S and U (screen space, after the interleave filter, before the denoise).
                const passes::TemporalOptions to = passes::temporal_options(snap);
                std::optional<passes::TemporalImages> ti;
                if (su && to.enabled) {
                    // Lights changed: the hierarchy was rebuilt because an emitter changed (not only the geometry).
                    const bool lights_changed = (f.lgh->rebuilt || f.lgh->updated) && snap.changed.emitters;
                    GL_TRY_ASSIGN(ti, passes::add_temporal(g, env, gb, unshadowed, *su, temporal, to, lights_changed));
                    su = passes::ShadowImages{ti->s, ti->u};
                    f.images["temporal.s"] = ti->s;
                    f.images["temporal.u"] = ti->u;
                    f.images["temporal.state"] = ti->state;
                    f.temporal = true;
                }
                if (su) {
                    GL_TRY_ASSIGN(indirect, passes::add_shadow_denoise(g, env, gb, unshadowed, *su));
                }
                if (ti && to.indirect) {   // temporal.indirect: the final indirect is accumulated too
                    f.images["indirect.denoised"] = indirect;
                    GL_TRY_ASSIGN(indirect, passes::add_temporal_indirect(g, env, gb, indirect, *ti, temporal, to));
                    f.images["temporal.indirect"] = indirect;
                    f.temporal_indirect = true;
                }
                f.images["indirect"] = indirect;
                terms.push_back(indirect);
            }
        }
        // Height-field GI on terrain pixels (sky + interreflection): only when the snapshot has terrain.
        if (!snap.terrains.empty()) {
            GL_TRY_ASSIGN(passes::HeightfieldOutputs hf, passes::add_heightfield(g, env, gb, terrain));
            if (hf.gi.valid()) {
                f.images["terrain.gi"] = hf.gi;
                f.images["terrain.sky"] = hf.sky;
                f.images["terrain.indirect"] = hf.indirect;
                if (hf.key.valid()) f.images["terrain.key"] = hf.key;
                terms.push_back(hf.gi);
            }
        }
        GL_TRY_ASSIGN(graph::ImageHandle final_image, passes::add_compose(g, env, gb.emission, terms));
        f.images["final"] = final_image;
        GL_TRY_ASSIGN(graph::ImageHandle ldr, passes::add_tonemap(g, env, final_image,
                                                                   static_cast<float>(snap.settings.real("exposure"))));
        f.images["final.ldr"] = ldr;
        return f;
    }
};

GpuRenderer::GpuRenderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
GpuRenderer::~GpuRenderer() = default;

rt::Result<std::unique_ptr<GpuRenderer>> GpuRenderer::create(vk::Context& ctx) {
    return std::unique_ptr<GpuRenderer>(new GpuRenderer(std::make_unique<Impl>(ctx)));
}

namespace {

// The stage outputs in the execution order of the passes that wrote them, scanned for non-finite values.
template <class Fetch>
rt::Status scan_non_finite(const graph::FrameGraph& g, const std::map<std::string, graph::ImageHandle>& images,
                           Fetch&& fetch) {
    std::map<uint32_t, std::pair<std::string, graph::ImageHandle>> by_resource;
    for (const auto& [name, h] : images) by_resource.emplace(h.index, std::make_pair(name, h));
    std::set<uint32_t> scanned;
    std::vector<rt::Image> kept;
    kept.reserve(by_resource.size());
    std::vector<StageImage> stages;
    for (const graph::PlanPass& p : g.plan().passes)
        for (const graph::PlanUse& u : p.uses) {
            auto it = by_resource.find(u.resource);
            if (!u.write || it == by_resource.end() || !scanned.insert(u.resource).second) continue;
            GL_TRY_ASSIGN(rt::Image im, fetch(it->second.second));
            kept.push_back(std::move(im));
            stages.push_back({it->second.first, rt::str("pass '", p.name, "'"), nullptr});
        }
    for (size_t i = 0; i < stages.size(); ++i) stages[i].image = &kept[i];
    return first_non_finite(stages);
}

// One frame; `lgh_overflowed` is set when the LGH storage was too small (it has been refitted: render again).
rt::Result<FrameOutputs> render_once(GpuRenderer::Impl& m, const FrameSnapshot& snap, const FrameRequest& request,
                                     bool& lgh_overflowed) {
    lgh_overflowed = false;
    // The memory budget, first before anything of this frame is allocated or uploaded: the storage the
    // settings size, what is resident, and last frame's transients as this frame's.
    const uint64_t budget = memory_budget_bytes(snap.settings, m.ctx.info().heap_size);
    GL_TRY_ASSIGN(MemoryEstimate planned, m.planned_storage(snap));
    planned.add("resident", m.other_resident());
    planned.add("transients", m.backend.pool().memory_bytes());
    GL_TRY(check_memory_budget(planned, budget, snap.settings, "the frame's storage"));
    GL_TRY(m.update(snap));
    graph::FrameGraph g(static_cast<uint32_t>(snap.width), static_cast<uint32_t>(snap.height));
    m.count_overdraw = request.stats;
    GL_TRY_ASSIGN(GpuRenderer::Impl::Frame f, m.build(g, snap));
    // Fragment counts of the splats that counted them (FrameRequest::stats): the VPLs' and the many lights', as
    // (count image, counter prefix).
    std::vector<std::pair<std::string, std::string>> overdraw;
    for (const char* prefix : {"lgh.", "many.lgh."})
        if (f.images.count(rt::str(prefix, "overdraw"))) overdraw.emplace_back(rt::str(prefix, "overdraw"), prefix);
    for (const auto& [image, prefix] : overdraw) g.export_resource(f.images.at(image));
    if (!overdraw.empty()) g.export_resource(f.images.at("gbuffer.position"));
    // debug.nonfinite: every stage output is kept and scanned after the frame.
    const bool scan = snap.settings.boolean("debug.nonfinite");
    if (scan)
        for (const auto& [name, h] : f.images)
            if (!f.history_name(h)) g.export_resource(h);
    g.export_resource(f.images.at("final"));
    g.export_resource(f.counters);
    if (f.vpls) g.export_resource(f.vpls->count);
    for (const std::string& name : request.exports) {
        if (name == "vpls" && f.vpls) {
            g.export_resource(f.vpls->vpls);
            continue;
        }
        if (name == "lgh" && f.lgh) continue;   // read from the persistent storage after the frame
        if (name == "many.lgh" && f.many) continue;
        if (name == "shadow.slots" && f.shadow_slots) {
            g.export_resource(*f.shadow_slots);
            continue;
        }
        auto it = f.images.find(name);
        if (it == f.images.end())
            return rt::Error{rt::str("stage output '", name, "' does not exist in this frame")};
        if (!f.history_name(it->second)) g.export_resource(it->second);   // the history is read from its owner
    }
    GL_TRY(g.compile());
    // ... then before the graph allocates its transients: everything resident now plus this plan's transients.
    MemoryEstimate need = m.held_storage();
    need.add("resident", m.other_resident());
    GL_TRY_ASSIGN(const uint64_t transient_bytes, m.transient_sizes.total(m.ctx, g.plan()));
    if (need.total() + transient_bytes > budget) {   // the slots one by one, for the message
        GL_TRY_ASSIGN(const std::vector<MemoryItem> slots, m.transient_sizes.items(m.ctx, g.plan()));
        for (const MemoryItem& it : slots) need.add(it.resource, it.bytes);
        GL_TRY(check_memory_budget(need, budget, snap.settings, "the frame"));   // fails: over by the sum above
    }
    GL_TRY_ASSIGN(graph::ExecuteResult ex, m.backend.execute(g));
    m.temporal.end_frame(g, f.temporal, f.temporal_indirect);

    FrameOutputs out;
    constexpr double k_mib = 1024.0 * 1024.0;
    out.counters["memory.budget_mib"] = double(budget) / k_mib;
    out.counters["memory.frame_mib"] = double(need.total() + transient_bytes) / k_mib;
    for (const MemoryItem& it : planned.items()) out.counters["memory.planned." + it.resource] = double(it.bytes);
    for (const char* storage : {"vpls", "lgh", "many_lights", "temporal_history", "resident"})
        out.counters[rt::str("memory.frame.", storage)] = double(need.bytes(storage));
    out.counters["memory.frame.transients"] = double(transient_bytes);
    out.plan = g.plan().dump();
    out.culled = ex.culled;
    for (const auto& t : ex.timings) out.passes.push_back({t.name, t.gpu_ms});
    out.timing_source = ex.timing_source;
    auto fetch = [&](graph::ImageHandle h) -> rt::Result<rt::Image> {
        if (const std::optional<std::string> t = f.history_name(h)) {   // imported history images
            VkFormat format{};
            GL_TRY_ASSIGN(auto bytes, m.temporal.download(m.ctx, *t, format));
            return to_image(bytes, format, uint32_t(snap.width), uint32_t(snap.height));
        }
        GL_TRY_ASSIGN(auto bytes, m.backend.download(g, h));
        const graph::PlanResource& r = g.plan().resources[h.index];
        return to_image(bytes, r.key.format, r.key.width, r.key.height);
    };
    if (scan) GL_TRY(scan_non_finite(g, f.images, fetch));
    GL_TRY_ASSIGN(out.final, fetch(f.images.at("final")));
    for (const std::string& name : request.exports) {
        if (name == "vpls" || name == "lgh" || name == "many.lgh") continue;
        if (name == "shadow.slots") {
            StageBuffer sb;
            GL_TRY_ASSIGN(sb.bytes, m.backend.download(g, *f.shadow_slots));
            sb.count = sb.bytes.size() / 8;
            out.buffers[name] = std::move(sb);
            continue;
        }
        GL_TRY_ASSIGN(out.images[name], fetch(f.images.at(name)));
    }
    if (f.vpls) {
        passes::VplStorage& vs = m.vpl_storage;
        vs.vpl_state = g.final_state(f.vpls->vpls);
        vs.count_state = g.final_state(f.vpls->count);
        if (f.vpls->slots.valid()) {   // persistent slots (lgh.update): their states and what they hold
            vs.slots_state = g.final_state(f.vpls->slots);
            vs.flags_state = g.final_state(f.vpls->flags);
            vs.emitter_keys = f.vpl_keys;
        }
        // Over the frame's renders (a refit or a void update renders it again, with the VPLs then imported).
        m.frame_regenerated += f.regenerated_emitters;
        out.counters["vpl.regenerated_emitters"] = m.frame_regenerated;
        if (f.vpls->generated) {
            uint32_t count[2];
            GL_TRY(vk::download(m.ctx, vs.count(), count, sizeof(count)));
            vs.inputs = f.vpl_inputs;
            vs.host_count = count[0];
            vs.host_overflow = count[1];
            vs.host_count_known = true;
        } else {
            out.imported.push_back("vpls");
        }
        out.counters["vpl.count"] = vs.host_count;
        out.counters["vpl.overflow"] = vs.host_overflow;
        out.counters["vpl.capacity"] = vs.capacity();
        if (request.want("vpls")) {
            StageBuffer sb;
            sb.count = vs.host_count;
            sb.bytes.resize(size_t(vs.host_count) * sizeof(shared::Vpl));
            GL_TRY(vk::download(m.ctx, vs.vpls(), sb.bytes.data(), sb.bytes.size()));
            out.buffers["vpls"] = std::move(sb);
        }
    }
    if (f.lgh) {
        m.lgh_storage.end_frame(g, f.lgh->rebuilt);
        if (f.update_mode && (f.lgh->rebuilt || f.lgh->updated)) m.lgh_update_state.end_frame(g);
        if (f.lgh->updated) m.lgh_update_state.swap_slots_with(m.lgh_storage);
        GL_TRY_ASSIGN(const shared::LghHeader hdr, m.lgh_storage.read_header(m.ctx));
        if (f.lgh->updated) {
            // A void update (a VPL left the root cell, the grid's level count or exponents no longer fit, or the
            // new layout outgrew the storage): the frame is rendered again with a rebuild.
            GL_TRY_ASSIGN(const uint32_t status, m.lgh_update_state.read_status(m.ctx));
            std::string reason = lgh::update_refusal(status);
            if (reason.empty() && hdr.overflow) {
                reason = "the new layout outgrew the storage";
                GL_TRY(m.lgh_storage.reserve(m.ctx, lgh::update_capacity(m.lgh_storage.capacity(), hdr.required_vertices)));
            }
            out.counters["lgh.update.status"] = status;
            if (!reason.empty()) {
                m.force_lgh_rebuild = true;
                lgh_overflowed = true;
                m.temporal.invalidate();
                ++m.lgh_voided;
                rt::log_info("lgh update void (", reason, "): the frame is rendered again with a rebuild");
            }
        }
        if (f.lgh->rebuilt) {
            m.force_lgh_rebuild = false;
            if (f.update_mode) m.lgh_update_state.set_grid(hdr);
            else m.lgh_update_state.clear_grid();
        }
        const uint64_t bytes = m.lgh_storage.bytes();
        // Read before fit(): a refit reallocates the storage and its contents are gone.
        if (request.want("lgh") && !hdr.overflow) {
            // As a build lays them out (after an update too: its lights are by slot, render/lgh/storage.h).
            GL_TRY_ASSIGN(const std::vector<shared::GridLight> lights, m.lgh_storage.read_lights(m.ctx, hdr));
            out.buffers["lgh.lights"] = stage_buffer_of(lights);
            out.buffers["lgh.header"] = stage_buffer_of_value(m.lgh_storage.build_light_ranges(hdr, lights));
        }
        if (f.lgh->rebuilt && f.update_mode) {
            // Room for the vertices updates add: 1.5 x what the build needed (fit() would leave 10 %); a refit
            // reallocates, so the frame is rendered again.
            m.lgh_params = f.lgh_params;
            if (lgh::update_refit_needed(m.lgh_storage.capacity(), hdr)) {
                GL_TRY(m.lgh_storage.reserve(m.ctx, lgh::update_capacity(m.lgh_storage.capacity(), hdr.required_vertices)));
                GL_TRY(m.lgh_update_state.reserve(m.ctx, m.lgh_storage.capacity()));
                lgh_overflowed = true;
                m.temporal.invalidate();
            }
        } else if (f.lgh->rebuilt) {
            m.lgh_params = f.lgh_params;
            GL_TRY_ASSIGN(const bool refit, m.lgh_storage.fit(m.ctx, hdr));
            lgh_overflowed = refit && hdr.overflow;
            if (lgh_overflowed) m.temporal.invalidate();   // this frame is rendered again: its history is not last frame's
        } else if (!f.lgh->updated) {
            out.imported.push_back("lgh");
        }
        out.counters["lgh.updated"] = f.lgh->updated ? 1.0 : 0.0;
        out.counters["lgh.update.voided"] = m.lgh_voided;
        if (f.lgh->updated) {   // the update's passes give the update time
            double ms = 0;
            for (const graph::PassTiming& t : ex.timings)
                if (t.name.rfind("lgh-update-", 0) == 0) ms += t.gpu_ms;
            out.counters["lgh.update_ms"] = ms;
        }
        // The build's own passes (not the splat's) give the build time.
        const std::vector<std::string> names = lgh::lgh_pass_names(f.lgh_params.mode, hdr.levels);
        std::vector<graph::PassTiming> build_timings;
        for (const graph::PassTiming& t : ex.timings)
            if (std::find(names.begin(), names.end(), t.name) != names.end()) build_timings.push_back(t);
        lgh::lgh_stats(hdr, build_timings, f.lgh->rebuilt, bytes).add_counters(out.counters);
    }
    if (f.many) {
        GL_TRY_ASSIGN(const bool many_overflowed,
                      passes::end_many_lights(m.ctx, g, m.many_lights, *f.many, request.want("many.lgh"), out));
        if (many_overflowed) {   // refitted: the frame is rendered again
            lgh_overflowed = true;
            m.temporal.invalidate();
        }
    }
    if (!overdraw.empty()) {
        GL_TRY_ASSIGN(const rt::Image position, fetch(f.images.at("gbuffer.position")));
        for (const auto& [image, p] : overdraw) {
            GL_TRY_ASSIGN(const rt::Image counts, fetch(f.images.at(image)));
            const passes::OverdrawStats st = passes::overdraw_stats(counts, position);
            out.counters[p + "overdraw.mean"] = st.mean_blended;
            out.counters[p + "overdraw.p95"] = st.p95_blended;
            out.counters[p + "overdraw.max"] = st.max_blended;
            out.counters[p + "rasterised.mean"] = st.mean_rasterised;
            out.counters[p + "rasterised.p95"] = st.p95_rasterised;
            out.counters[p + "rasterised.max"] = st.max_rasterised;
        }
    }
    GpuCounters c{};
    GL_TRY(vk::download(m.ctx, m.counters, &c, sizeof(c)));
    out.counters["rays.bound_hits"] = c.direct_bound_hits;
    out.counters["triangles.dropped"] = m.geometry.degenerate_dropped();
    return out;
}

}  // namespace

rt::Result<FrameOutputs> GpuRenderer::render(const FrameSnapshot& snap, const FrameRequest& request) {
    bool overflowed = false;
    impl_->lgh_voided = 0;
    impl_->frame_regenerated = 0;
    GL_TRY_ASSIGN(FrameOutputs out, render_once(*impl_, snap, request, overflowed));
    // The hierarchy needed more vertices than the storage's first guess (it was refitted: build it again), or a
    // dynamic update was void (rebuild; which may refit once more).
    for (int attempt = 0; overflowed && attempt < 2; ++attempt) {
        GL_TRY_ASSIGN(out, render_once(*impl_, snap, request, overflowed));
    }
    if (overflowed) return rt::Error{"lgh: the hierarchy still overflowed its storage after refitting it"};
    return out;
}

rt::Result<std::string> GpuRenderer::plan(const FrameSnapshot& snap) {
    Impl& m = *impl_;
    GL_TRY(m.update(snap));
    graph::FrameGraph g(static_cast<uint32_t>(snap.width), static_cast<uint32_t>(snap.height));
    m.count_overdraw = false;
    GL_TRY_ASSIGN(Impl::Frame f, m.build(g, snap));
    g.export_resource(f.images.at("final"));
    GL_TRY(g.compile());
    return g.plan().dump();
}

}  // namespace render
