#include "render/cpu/cpu_many_lights.h"

#include "render/cpu/cpu_lgh_shadow.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "render/cpu/lgh_build.h"
#include "render/lgh/many_lights.h"
#include "render/lgh/params.h"
#include "render/passes/lgh_shadow.h"
#include "render/passes/many_lights.h"

namespace render::cpu {

rt::Result<ManyLightsCpu> cpu_many_lights(const FrameSnapshot& snap, const GBufferImages& g, const RayScene& rays,
                                          const shared::LghHeader* header,
                                          const std::vector<shared::GridLight>* lights) {
    ManyLightsCpu r;
    const lgh::ManyLights members = lgh::many_light_members(snap);
    if (members.empty()) return r;
    r.members = static_cast<uint32_t>(members.members.size());
    const std::vector<shared::Vpl> vpls = lgh::many_light_vpls(snap, members);
    if (header && lights) {
        r.header = *header;
        r.lights = *lights;
    } else {
        GL_TRY_ASSIGN(const lgh::LghParams lp, lgh::params_from_settings(snap.settings, snap.scene_radius));
        CpuLghOptions o;
        o.accumulation = lp.accumulation;
        o.min_root_size = lp.min_root_size;
        o.chunk = lp.chunk;
        GL_TRY_ASSIGN(CpuLgh built, build_lgh_cpu(vpls, o));
        r.header = built.header;
        r.lights = std::move(built.lights);
    }
    const passes::SplatOptions so = passes::many_light_splat_options(snap);   // the GPU's options, read once
    shared::SplatParams sp = splat_params(r.header, so.alpha, so.min_level, so.eps);
    sp.profile = so.profile;
    r.unshadowed = cpu_lgh_splat(g, r.lights, vpls, sp);
    r.direct = r.unshadowed;
    if (so.shadow_samples > 0) {
        const shared::ShadowParams shp = passes::shadow_params(so);
        const ShadowSelection sel = cpu_shadow_select(g, r.lights, sp, shp);
        ShadowTrace su = cpu_shadow_trace(g, r.lights, sel, sp, shp, rays, snap.ray_epsilon);
        r.direct = cpu_shadow_denoise(g, r.unshadowed, su, passes::k_shadow_denoise_steps);
        r.s = std::move(su.s);
        r.u = std::move(su.u);
    }
    return r;
}

}  // namespace render::cpu
