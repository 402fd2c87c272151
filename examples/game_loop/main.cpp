// A minimal game loop embedding gridlight through its public API: build the `arena` level, let an ECS system of
// the game pulse its small coloured lights (the arena's own orbits move them), render N frames headless and print
// each frame's timings.
//
//   game_loop [--frames N] [--size WxH] [--lights N] [--set key=value]... [--passes]
//
// One line per frame: "frame I: cpu_ms=... gpu_ms=... passes=... lights=... mean=..." (cpu_ms: wall clock
// of render(), extract and GPU wait included; gpu_ms: the sum of the frame graph's per-pass GPU timestamps;
// mean: the final image's mean linear radiance). --passes adds one line per pass.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "ecs/components/point_light.h"
#include "render/api/gridlight.h"

namespace {

// Game state on the light entities: the intensity the level gave them and how they pulse.
struct Pulse {
    glm::vec3 base{1.0f};
    float speed = 1.0f;   // rad/s
    float phase = 0.0f;   // rad
};

// The game's update system: every light's intensity breathes between 50% and 100% of its base.
void pulse_lights(ecs::Registry& registry, const ecs::FrameContext& ctx) {
    for (auto [e, pulse] : registry.view<Pulse>().each()) {
        const float k = 0.75f + 0.25f * std::sin(pulse.speed * float(ctx.time) + pulse.phase);
        const glm::vec3 intensity = pulse.base * k;
        registry.patch<ecs::PointLight>(e, [&](ecs::PointLight& light) { light.intensity = intensity; });
    }
}

int usage(const char* message) {
    std::fprintf(stderr, "game_loop: %s\nusage: game_loop [--frames N] [--size WxH] [--lights N] [--set key=value]... [--passes]\n",
                 message);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    int frames = 10, width = 256, height = 256;
    unsigned lights = 300;
    bool per_pass = false;
    render::api::RendererOptions options;
    for (int i = 1; i < argc; ++i) {
        const std::string_view arg = argv[i];
        const bool has_value = i + 1 < argc;
        if (arg == "--frames" && has_value) {
            frames = std::atoi(argv[++i]);
            if (frames < 1) return usage("--frames must be at least 1");
        } else if (arg == "--size" && has_value) {
            if (std::sscanf(argv[++i], "%dx%d", &width, &height) != 2 || width < 1 || height < 1)
                return usage("--size takes WxH, e.g. 256x256");
        } else if (arg == "--lights" && has_value) {
            lights = unsigned(std::strtoul(argv[++i], nullptr, 10));
        } else if (arg == "--set" && has_value) {
            if (rt::Status s = options.settings.set_assignment(argv[++i]); !s) return usage(s.error().message.c_str());
        } else if (arg == "--passes") {
            per_pass = true;
        } else {
            return usage(rt::str("unknown argument '", arg, "'").c_str());
        }
    }

    render::api::apply_process_settings();
    auto renderer = render::api::Renderer::create(options);
    if (!renderer) {
        std::fprintf(stderr, "game_loop: %s\n", renderer.error().message.c_str());
        return 1;
    }
    std::printf("device: %s\n", (*renderer)->device_description().c_str());

    render::api::ArenaOptions arena;
    arena.point_lights = lights;
    render::api::Scene scene = render::api::make_arena(arena);
    std::vector<std::pair<ecs::Entity, glm::vec3>> point_lights;
    for (auto [e, light] : scene.registry.view<ecs::PointLight>().each()) point_lights.emplace_back(e, light.intensity);
    const uint32_t n = uint32_t(point_lights.size());
    for (uint32_t k = 0; k < n; ++k)
        scene.registry.emplace<Pulse>(point_lights[k].first, Pulse{point_lights[k].second, 2.0f + 0.5f * float(k % 5), 0.7f * float(k)});

    ecs::Schedule schedule;
    schedule.add(ecs::Phase::update, "pulse-lights", pulse_lights);
    render::api::add_scene_systems(schedule, scene);   // the arena's orbits, ball and camera path

    const double dt = scene.frame_seconds;
    for (int i = 0; i < frames; ++i) {
        const ecs::FrameContext ctx{uint64_t(i), i ? dt : 0.0, double(i) * dt};
        schedule.run(ecs::Phase::update, scene.registry, ctx);

        const auto start = std::chrono::steady_clock::now();
        auto out = (*renderer)->render(scene, render::api::FrameInfo::from(ctx, width, height));
        const double cpu_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        if (!out) {
            std::fprintf(stderr, "game_loop: frame %d: %s\n", i, out.error().message.c_str());
            return 1;
        }
        double sum = 0.0;
        for (size_t p = 0; p < out->final.pixel_count(); ++p)
            for (int c = 0; c < 3; ++c) sum += out->final.rgba[p * 4 + c];
        const double mean = sum / double(3 * out->final.pixel_count());
        std::printf("frame %d: cpu_ms=%.3f gpu_ms=%.3f passes=%zu lights=%u mean=%.6g\n", i, cpu_ms,
                    render::api::total_gpu_ms(*out), out->passes.size(), n, mean);
        if (per_pass)
            for (const render::api::PassTiming& p : out->passes) std::printf("  %-24s %8.3f ms\n", p.name.c_str(), p.gpu_ms);
    }
    return 0;
}
