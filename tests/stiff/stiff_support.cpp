#include "tests/stiff/stiff_support.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "ecs/components/point_light.h"
#include "ecs/components/spot_light.h"
#include "ecs/components/transform.h"
#include "ecs/components/vpl_emitter.h"
#include "render/cpu/cpu_lgh_splat.h"
#include "render/gpu_renderer.h"
#include "render/lgh/runner.h"
#include "render/lgh/storage.h"
#include "render/passes/pipeline_cache.h"
#include "runtime/metrics/image_diff.h"
#include "runtime/scene/builtin_scenes.h"
#include "runtime/scene/loader_transform.h"
#include "shared/color.h"
#include "shared/random.h"
#include "tests/support/gpu_test.h"
#include "tests/support/render_test.h"

namespace stiff {
namespace {

template <class T>
std::vector<T> buffer_of(const render::FrameOutputs& out, const std::string& name) {
    auto it = out.buffers.find(name);
    if (it == out.buffers.end()) return {};
    const size_t stored = it->second.bytes.size() / sizeof(T);
    std::vector<T> v(it->second.count > 0 ? std::min<size_t>(it->second.count, stored) : stored);
    if (!v.empty()) std::memcpy(v.data(), it->second.bytes.data(), v.size() * sizeof(T));
    return v;
}

}  // namespace

void report(const std::string& name, double error, double yardstick, const std::string& yardstick_what, double bound) {
    std::printf("stiff-case %-28s error %.4g  yardstick %.4g (%s)  bound %.4g\n", name.c_str(), error, yardstick,
                yardstick_what.c_str(), bound);
    std::fflush(stdout);
}

bool all_finite(const rt::Image& im) { return rt::count_non_finite(im) == 0; }

double image_sum(const rt::Image& im) {
    double t = 0;
    for (size_t i = 0; i < im.rgba.size(); i += 4) t += double(im.rgba[i]) + im.rgba[i + 1] + im.rgba[i + 2];
    return t;
}

double image_max_abs(const rt::Image& im) {
    double m = 0;
    for (size_t i = 0; i < im.rgba.size(); i += 4)
        for (int c = 0; c < 3; ++c) m = std::max(m, double(std::abs(im.rgba[i + c])));
    return m;
}

// ---------------------------------------------------------------------------------------------------------
// Frames

rt::Settings frame_settings(const std::string& gi, int vpl_count) {
    rt::Settings s;
    EXPECT_TRUE(s.set("gi", gi).ok());
    EXPECT_TRUE(s.set("vpl.count", std::to_string(vpl_count)).ok());
    EXPECT_TRUE(s.set("lgh.alpha", "2").ok());
    return s;
}

Frame render_frame(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                   const std::vector<std::string>& extra) {
    Frame f;
    test::RenderSetup setup;
    setup.width = setup.height = size;
    setup.settings = settings;
    auto snap = test::snapshot_of(scene, setup);
    if (!snap.ok()) {
        ADD_FAILURE() << "extract: " << snap.error().message;
        return f;
    }
    f.snap = std::move(*snap);
    render::FrameRequest req;
    req.exports = {"gbuffer.ids", "gbuffer.position"};
    if (settings.choice("gi") != "direct") req.exports.push_back("indirect");
    req.exports.insert(req.exports.end(), extra.begin(), extra.end());
    auto gpu = render::GpuRenderer::create(ctx);
    if (!gpu.ok()) {
        ADD_FAILURE() << "renderer: " << gpu.error().message;
        return f;
    }
    auto out = (*gpu)->render(f.snap, req);
    if (!out.ok()) {
        ADD_FAILURE() << "render: " << out.error().message;
        return f;
    }
    f.out = std::move(*out);
    return f;
}

FrameError lgh_vs_ir(render::vk::Context& ctx, const rt::Scene& scene, int size, const rt::Settings& settings,
                     const std::vector<uint8_t>* region) {
    FrameError e;
    rt::Settings s = settings;
    EXPECT_TRUE(s.set("gi", "lgh").ok());
    e.lgh = render_frame(ctx, scene, size, s, {"vpls", "lgh"});
    EXPECT_TRUE(s.set("gi", "ir").ok());
    e.ir = render_frame(ctx, scene, size, s);
    if (!e.lgh.out.images.count("indirect") || !e.ir.out.images.count("indirect")) {
        e.relmse = 1e30;
        return e;
    }
    const rt::Image& ids = e.ir.image("gbuffer.ids");
    std::vector<uint8_t> mask = test::interior_mask(ids, e.lgh.image("gbuffer.ids"));
    if (region) {
        for (size_t i = 0; i < mask.size(); ++i) mask[i] = mask[i] && (*region)[i];
        e.relmse = region_relmse(e.lgh.image("indirect"), e.ir.image("indirect"), mask);
    } else {
        e.relmse = test::masked_relmse(e.lgh.image("indirect"), e.ir.image("indirect"), mask);
    }
    const auto vpls = buffer_of<shared::Vpl>(e.lgh.out, "vpls");
    const auto header = buffer_of<shared::LghHeader>(e.lgh.out, "lgh.header");
    const auto lights = buffer_of<shared::GridLight>(e.lgh.out, "lgh.lights");
    e.vpls = uint32_t(vpls.size());
    if (header.empty()) {
        ADD_FAILURE() << "no lgh.header exported";
        e.level_energy_error = 1e30;
    } else {
        e.level_energy_error = level_energy_error(header[0], lights, vpls);
        const shared::LghHeader& h = header[0];
        e.lgh_summary = "exported vpls " + std::to_string(vpls.size()) + ", header vpl_count " +
                        std::to_string(h.vpl_count) + " valid " + std::to_string(h.valid_vpls) + " lights " +
                        std::to_string(h.lights) + " (exported " + std::to_string(lights.size()) + ") levels " +
                        std::to_string(h.levels) + " overflow " + std::to_string(h.overflow) + " required " +
                        std::to_string(h.required_vertices) + " vertices " + std::to_string(h.vertices);
    }
    return e;
}

double region_relmse(const rt::Image& test, const rt::Image& ref, const std::vector<uint8_t>& mask) {
    double mean = 0;
    size_t n = 0;
    for (size_t p = 0; p < mask.size(); ++p)
        if (mask[p])
            for (int c = 0; c < 3; ++c, ++n) mean += ref.rgba[p * 4 + c];
    if (n == 0) return 0.0;
    mean /= double(n);
    const double floor2 = (0.01 * mean) * (0.01 * mean);
    double sum = 0;
    for (size_t p = 0; p < mask.size(); ++p)
        if (mask[p])
            for (int c = 0; c < 3; ++c) {
                const double a = test.rgba[p * 4 + c], b = ref.rgba[p * 4 + c];
                const double den = b * b + floor2;
                sum += den > 0 ? (a - b) * (a - b) / den : (a == b ? 0.0 : 1e30);
            }
    return sum / double(n);
}

double level_energy_error(const shared::LghHeader& h, const std::vector<shared::GridLight>& lights,
                          const std::vector<shared::Vpl>& vpls) {
    double flux = 0;
    for (const shared::Vpl& v : vpls)
        if (shared::lgh_vpl_valid(v.position, v.flux)) flux += shared::luminance(v.flux);
    double worst = 0;
    for (uint32_t l = 1; l <= h.levels && l <= shared::k_lgh_max_levels; ++l) {
        const shared::LghLevel& lv = h.level[l - 1];
        double sum = 0;
        for (uint32_t i = lv.light_first; i < lv.light_first + lv.light_count && i < lights.size(); ++i)
            sum += shared::luminance(lights[i].intensity);
        worst = std::max(worst, flux > 0 ? std::abs(sum - flux) / flux : std::abs(sum));
    }
    return worst;
}

const FrameError& cornell_yardstick(render::vk::Context& ctx) {
    static std::unique_ptr<FrameError> cached;
    if (!cached) {
        auto scene = rt::make_builtin_scene("cornell");
        EXPECT_TRUE(scene.ok());
        cached = std::make_unique<FrameError>(
            lgh_vs_ir(ctx, *scene, k_frame_size, frame_settings("lgh", k_frame_vpls)));
    }
    return *cached;
}

ecs::Entity add_spot(rt::Scene& s, glm::vec3 pos, glm::vec3 target, glm::vec3 intensity, float inner, float outer,
                     uint32_t paths, uint32_t bounces) {
    ecs::Entity e = s.registry.create();
    ecs::Transform t;
    t.position = pos;
    const glm::vec3 fwd = glm::normalize(target - pos);
    const glm::dvec3 up = std::abs(fwd.y) > 0.9f ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    t.rotation = rt::loader::look_rotation(glm::dvec3(fwd), up);
    s.registry.emplace<ecs::Transform>(e, t);
    ecs::SpotLight sl;
    sl.intensity = intensity;
    sl.inner_cone = inner;
    sl.outer_cone = outer;
    s.registry.emplace<ecs::SpotLight>(e, sl);
    ecs::VplEmitter em;
    em.path_budget = paths;
    em.max_bounces = bounces;
    s.registry.emplace<ecs::VplEmitter>(e, em);
    return e;
}

ecs::Entity add_point(rt::Scene& s, glm::vec3 pos, glm::vec3 intensity, uint32_t paths, uint32_t bounces) {
    ecs::Entity e = s.registry.create();
    ecs::Transform t;
    t.position = pos;
    s.registry.emplace<ecs::Transform>(e, t);
    ecs::PointLight pl;
    pl.intensity = intensity;
    s.registry.emplace<ecs::PointLight>(e, pl);
    ecs::VplEmitter em;
    em.path_budget = paths;
    em.max_bounces = bounces;
    s.registry.emplace<ecs::VplEmitter>(e, em);
    return e;
}

// ---------------------------------------------------------------------------------------------------------
// Raw VPL sets

render::cpu::GBufferImages receiver_plane(int size, float extent) {
    render::cpu::GBufferImages g;
    g.position = rt::Image(size, size);
    g.normal = rt::Image(size, size);
    g.albedo = rt::Image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float* p = g.position.pixel(x, y);
            p[0] = extent * (2.0f * (float(x) + 0.5f) / float(size) - 1.0f);
            p[1] = 0.0f;
            p[2] = extent * (2.0f * (float(y) + 0.5f) / float(size) - 1.0f);
            p[3] = 1.0f;
            float* n = g.normal.pixel(x, y);
            n[1] = 1.0f;
            float* a = g.albedo.pixel(x, y);
            a[0] = a[1] = a[2] = 0.5f;
            a[3] = 1.0f;
        }
    return g;
}

shared::Vpl make_vpl(glm::vec3 p, glm::vec3 n, glm::vec3 flux, uint32_t slot) {
    shared::Vpl v{};
    v.position = p;
    v.normal = n;
    v.flux = flux;
    v.slot = slot;
    return v;
}

std::vector<shared::Vpl> vpl_cloud(uint32_t n, glm::vec3 lo, glm::vec3 hi, glm::vec3 total, uint32_t seed) {
    std::vector<shared::Vpl> v;
    v.reserve(n);
    for (uint32_t i = 0; i < n; ++i) {
        auto u = [&](uint32_t k) { return shared::u32_to_unit(shared::hash3(seed, i, k)); };
        const glm::vec3 p = lo + (hi - lo) * glm::vec3(u(0), u(1), u(2));
        // A normal within 60 degrees of straight down.
        const float phi = 6.2831853f * u(3), c = 1.0f - 0.5f * u(4), s = std::sqrt(std::max(0.0f, 1.0f - c * c));
        v.push_back(make_vpl(p, glm::vec3(s * std::cos(phi), -c, s * std::sin(phi)), total / float(n), i));
    }
    return v;
}


VplSplat splat_vpls(render::vk::Context& ctx, const std::vector<shared::Vpl>& vpls,
                    const render::cpu::GBufferImages& g, const VplSplatOptions& o) {
    VplSplat r;
    const uint32_t n = uint32_t(vpls.size()), cap = std::max<uint32_t>(n, 1u);
    auto bufs = render::lgh::upload_vpls(ctx, vpls, n, cap);
    if (!bufs.ok()) {
        ADD_FAILURE() << "upload: " << bufs.error().message;
        return r;
    }
    render::lgh::LghStorage storage;
    render::lgh::LghRunner runner(ctx, test::pipeline_cache(ctx));
    render::lgh::LghParams params;
    params.min_root_size = o.min_root_size;
    auto run = runner.build(bufs->vpls, bufs->count, cap, storage, params);
    if (!run.ok()) {
        ADD_FAILURE() << "LGH build: " << run.error().message;
        return r;
    }
    r.header = run->header;
    auto lights = storage.read_lights(ctx, r.header);
    if (!lights.ok()) {
        ADD_FAILURE() << "read lights: " << lights.error().message;
        return r;
    }
    r.lights = std::move(*lights);

    // Energy: every level's intensities sum to the VPLs' flux (luminance, double sums).
    r.max_level_energy_error = level_energy_error(r.header, r.lights, vpls);

    const shared::SplatParams sp = render::cpu::splat_params(r.header, o.alpha, o.min_level, o.eps);
    r.lgh = render::cpu::cpu_lgh_splat(g, r.lights, vpls, sp);

    const std::vector<shared::Vpl>& ref_vpls = o.reference_vpls.empty() ? vpls : o.reference_vpls;
    const int w = g.position.width, h = g.position.height;
    r.reference = rt::Image(w, h);
    const float eps2 = o.eps * o.eps;
    for (size_t i = 0; i < size_t(w) * h * 4; i += 4) {
        if (!(g.position.rgba[i + 3] > 0.0f)) continue;
        const glm::vec3 x(g.position.rgba[i], g.position.rgba[i + 1], g.position.rgba[i + 2]);
        const glm::vec3 nx(g.normal.rgba[i], g.normal.rgba[i + 1], g.normal.rgba[i + 2]);
        const glm::vec3 a(g.albedo.rgba[i], g.albedo.rgba[i + 1], g.albedo.rgba[i + 2]);
        double sum[3] = {0, 0, 0};
        for (const shared::Vpl& v : ref_vpls) {
            const glm::vec3 c = shared::vpl_contribution(v, x, nx, a, eps2);
            for (int k = 0; k < 3; ++k) sum[k] += c[k];
        }
        for (int k = 0; k < 3; ++k) r.reference.rgba[i + k] = float(sum[k]);
        r.reference.rgba[i + 3] = 1.0f;
    }
    auto d = rt::metrics::relmse(r.lgh, r.reference);
    r.relmse = d.ok() ? *d : 1e30;
    return r;
}

}  // namespace stiff
