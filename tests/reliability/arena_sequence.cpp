#include "tests/reliability/arena_sequence.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdio>

#include "ecs/components/directional_light.h"
#include "ecs/components/vpl_emitter.h"
#include "runtime/scene/animation.h"
#include "runtime/scene/scene_file.h"

namespace reliability {

rt::Result<std::unique_ptr<ArenaSequence>> ArenaSequence::create(const ArenaConfig& config) {
    std::unique_ptr<ArenaSequence> seq(new ArenaSequence());
    seq->config_ = config;
    GL_TRY_ASSIGN(seq->scene_, rt::load_scene("arena"));
    if (config.sun_vpl_paths > 0) {
        ecs::Registry& r = seq->scene_.registry;
        ecs::Entity sun = ecs::null;
        for (auto [e, l] : r.view<ecs::DirectionalLight>().each()) {
            (void)l;
            sun = e;
        }
        if (sun == ecs::null) return rt::Error{"arena: no directional light to emit VPLs from"};
        ecs::VplEmitter em;
        em.path_budget = config.sun_vpl_paths;
        em.max_bounces = config.sun_vpl_bounces;
        em.seed = 7;
        r.emplace<ecs::VplEmitter>(sun, em);
    }
    return seq;
}

rt::Result<render::FrameSnapshot> ArenaSequence::snapshot(uint64_t index) {
    const double dt = scene_.frame_seconds;
    const ecs::FrameContext fc{index, index ? dt : 0.0, double(index) * dt};
    rt::animate(scene_.registry, fc);
    render::ExtractRequest req;
    req.width = config_.width;
    req.height = config_.height;
    req.frame = index;
    req.time = fc.time;
    req.overrides = config_.settings;
    return extractor_.extract(scene_, req);
}

rt::Settings sequence_settings() {
    rt::Settings s;
    (void)s.set("temporal", "auto");
    return s;
}

uint64_t resident_bytes() {
    FILE* f = std::fopen("/proc/self/statm", "r");
    if (!f) return 0;
    unsigned long long size = 0, resident = 0;
    const int n = std::fscanf(f, "%llu %llu", &size, &resident);
    std::fclose(f);
    if (n != 2) return 0;
    return resident * static_cast<uint64_t>(sysconf(_SC_PAGESIZE));
}

uint64_t heap_in_use_bytes() {
    const struct mallinfo2 mi = mallinfo2();
    return static_cast<uint64_t>(mi.uordblks) + static_cast<uint64_t>(mi.hblkhd);
}

}  // namespace reliability
