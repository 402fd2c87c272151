#include "render/lgh/many_lights.h"

namespace render::lgh {

bool many_light_eligible(const shared::GpuLight& light) {
    return light.kind == shared::k_light_point && !(light.range > 0.0f);
}

ManyLights many_light_members(const FrameSnapshot& snap) {
    ManyLights m;
    m.member.assign(snap.lights.size(), 0);
    const std::string mode = snap.settings.choice("direct.many_lights");
    if (mode == "off") return m;
    std::vector<uint32_t> eligible;
    for (uint32_t i = 0; i < snap.lights.size(); ++i)
        if (many_light_eligible(snap.lights[i])) eligible.push_back(i);
    const long long threshold = snap.settings.integer("direct.many_lights.threshold");
    if (mode == "auto" && static_cast<long long>(eligible.size()) <= threshold) return m;
    for (uint32_t i : eligible) m.member[i] = 1;
    m.members = std::move(eligible);
    return m;
}

std::vector<shared::Vpl> many_light_vpls(const FrameSnapshot& snap, const ManyLights& members) {
    std::vector<shared::Vpl> out;
    out.reserve(members.members.size());
    for (uint32_t i : members.members) {
        const shared::GpuLight& l = snap.lights[i];
        shared::Vpl v{};
        v.position = l.position;
        v.slot = i;
        v.normal = glm::vec3(0.0f);
        v.emitter = ~0u;
        v.flux = shared::isotropic_flux(l.color);
        out.push_back(v);
    }
    return out;
}

}  // namespace render::lgh
