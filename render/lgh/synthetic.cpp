#include "render/lgh/synthetic.h"

#include <cmath>

#include "shared/random.h"

namespace render::lgh {
namespace {

using glm::vec3;

struct Rng {
    uint32_t key, n = 0;
    float next() { return shared::u32_to_unit(shared::hash2(key, n++)); }
};

vec3 random_unit(Rng& r) {
    const float z = 2.0f * r.next() - 1.0f, phi = 6.2831853f * r.next();
    const float s = std::sqrt(std::max(0.0f, 1.0f - z * z));
    return {s * std::cos(phi), s * std::sin(phi), z};
}

vec3 random_flux(Rng& r) {
    // Heavy tail: most VPLs dim (later bounces), a few bright.
    const float u = r.next();
    const float scale = 1e-3f * std::pow(std::max(u, 1e-4f), -1.5f);
    const vec3 tint(0.3f + 0.7f * r.next(), 0.3f + 0.7f * r.next(), 0.3f + 0.7f * r.next());
    return scale * tint;
}

}  // namespace

std::vector<shared::Vpl> synthetic_room_vpls(uint32_t count, uint32_t seed, float size) {
    std::vector<shared::Vpl> out(count);
    // Surfaces: 6 walls (area size^2 each), box A (0.2 size), box B (0.3 size), sphere (radius 0.12 size).
    const float a = 0.2f * size, b = 0.3f * size, rs = 0.12f * size;
    const vec3 box_a_lo(0.15f * size, 0.0f, 0.2f * size), box_b_lo(0.55f * size, 0.0f, 0.5f * size);
    const vec3 sphere_c(0.35f * size, 0.5f * size, 0.7f * size);
    const float areas[4] = {6.0f * size * size, 5.0f * a * a, 5.0f * b * b, 4.0f * 3.1415927f * rs * rs};
    const float total = areas[0] + areas[1] + areas[2] + areas[3];
    const vec3 spots[3] = {vec3(0.5f, 0.0f, 0.5f) * size, vec3(0.0f, 0.6f, 0.3f) * size, vec3(0.62f, 0.3f, 0.5f) * size};
    for (uint32_t i = 0; i < count; ++i) {
        Rng r{shared::hash2(seed, i)};
        shared::Vpl& v = out[i];
        v.slot = i;
        v.emitter = 0;
        v.pad0 = 0;
        v.flux = random_flux(r);
        const float pick = r.next() * total;
        const float u = r.next(), w = r.next();
        if (r.next() < 0.05f) {
            // A tight spot (a spot light's bounces), on the floor or a wall.
            const int s = int(r.next() * 3.0f) % 3;
            const vec3 n = s == 1 ? vec3(1, 0, 0) : vec3(0, 1, 0);
            const vec3 t = s == 1 ? vec3(0, 1, 0) : vec3(1, 0, 0), bt = glm::cross(n, t);
            v.position = spots[s] + (0.01f * size) * ((u - 0.5f) * t + (w - 0.5f) * bt);
            v.normal = n;
            v.flux *= 4.0f;
        } else if (pick < areas[0]) {
            const int wall = int(r.next() * 6.0f) % 6, axis = wall % 3;
            const bool high = wall >= 3;
            vec3 p(0.0f), n(0.0f);
            p[axis] = high ? size : 0.0f;
            p[(axis + 1) % 3] = u * size;
            p[(axis + 2) % 3] = w * size;
            n[axis] = high ? -1.0f : 1.0f;
            v.position = p;
            v.normal = n;
        } else if (pick < areas[0] + areas[1] + areas[2]) {
            const bool first = pick < areas[0] + areas[1];
            const float e = first ? a : b;
            const vec3 lo = first ? box_a_lo : box_b_lo;
            const int face = int(r.next() * 5.0f) % 5;   // no bottom face
            vec3 p, n(0.0f);
            if (face == 4) {
                p = lo + vec3(u * e, e, w * e);
                n = vec3(0, 1, 0);
            } else {
                // Faces 0/1: x = lo.x / lo.x + e; 2/3: z = lo.z / lo.z + e.
                const int axis = face < 2 ? 0 : 2;
                const bool high = face % 2 == 1;
                p = lo + vec3(u * e, w * e, u * e);
                p[axis] = lo[axis] + (high ? e : 0.0f);
                n[axis] = high ? 1.0f : -1.0f;
            }
            v.position = p;
            v.normal = n;
        } else {
            const vec3 d = random_unit(r);
            v.position = sphere_c + rs * d;
            v.normal = d;
        }
    }
    return out;
}

std::vector<shared::Vpl> synthetic_volume_vpls(uint32_t count, uint32_t seed, glm::vec3 lo, glm::vec3 hi) {
    std::vector<shared::Vpl> out(count);
    for (uint32_t i = 0; i < count; ++i) {
        Rng r{shared::hash2(seed ^ 0x9e3779b9u, i)};
        shared::Vpl& v = out[i];
        v.position = lo + (hi - lo) * vec3(r.next(), r.next(), r.next());
        v.normal = random_unit(r);
        v.flux = random_flux(r);
        v.slot = i;
        v.emitter = 0;
        v.pad0 = 0;
    }
    return out;
}

}  // namespace render::lgh
