// Direct light from the analytic lights (point, spot, directional, area) at a diffuse surface point: the
// unshadowed contribution of one light sample; the caller traces the shadow ray (GPU BVH or Embree) and adds
// contribution × visibility. Units as in DESIGN.md §6; Lambertian BRDF albedo/π.
#ifndef GRID_SHARED_LIGHTS_H
#define GRID_SHARED_LIGHTS_H
#include "lang.h"
#include "random.h"
#include "ray.h"
#include "scene_types.h"

GRID_SHARED_BEGIN

struct LightSample {
    vec3 direction;     // unit, from the surface point toward the sampled light point
    float distance;     // to the sampled point (k_infinite_distance for directional lights)
    vec3 contribution;  // outgoing radiance at the surface from this sample if unoccluded, W/(m²·sr)
    float pad0;
};

GRID_CONST float k_infinite_distance = 1e30f;

// glTF KHR_lights_punctual's smooth range window: (1 - (d/range)^4)^2, clamped; range 0 = unbounded.
GRID_FN float range_window(float d, float range) {
    if (range <= 0.0f) return 1.0f;
    float r = d / range;
    float r2 = r * r;
    float w = clamp(1.0f - r2 * r2, 0.0f, 1.0f);
    return w * w;
}

// Spot cone falloff (glTF's): 0 outside the outer cone, 1 inside the inner cone, squared linear ramp in cos.
GRID_FN float spot_falloff(float cos_angle, float cos_inner, float cos_outer) {
    float t = clamp((cos_angle - cos_outer) / max(cos_inner - cos_outer, 1e-4f), 0.0f, 1.0f);
    return t * t;
}

// One sample of light `l` seen from surface point x with unit normal n and diffuse albedo. `u` are two
// uniform numbers (used by area lights); `inv_samples` = 1 / (samples taken of this light).
GRID_FN LightSample sample_light(GpuLight l, vec3 x, vec3 n, vec3 albedo, vec2 u, float inv_samples) {
    LightSample s;
    s.contribution = vec3(0.0f);
    s.pad0 = 0.0f;
    vec3 brdf = albedo * k_inv_pi;
    if (l.kind == k_light_directional) {
        s.direction = -l.direction;
        s.distance = k_infinite_distance;
        s.contribution = brdf * l.color * max(dot(n, s.direction), 0.0f);
        return s;
    }
    vec3 p = l.position;
    if (l.kind == k_light_area) {
        p = l.position + (2.0f * u.x - 1.0f) * l.axis_u + (2.0f * u.y - 1.0f) * l.axis_v;
    }
    vec3 to_light = p - x;
    float d2 = dot(to_light, to_light);
    float d = sqrt(d2);
    s.direction = d > 0.0f ? to_light / d : n;
    s.distance = d;
    if (d2 <= 0.0f) return s;
    float cos_x = max(dot(n, s.direction), 0.0f);
    if (l.kind == k_light_area) {
        float cos_l = dot(l.direction, -s.direction);
        cos_l = l.two_sided != 0u ? abs(cos_l) : max(cos_l, 0.0f);
        float area = 4.0f * length(l.axis_u) * length(l.axis_v);
        s.contribution = brdf * l.color * (cos_x * cos_l * area * inv_samples / d2);
        return s;
    }
    float atten = range_window(d, l.range) / d2;
    if (l.kind == k_light_spot) {
        atten = atten * spot_falloff(dot(l.direction, -s.direction), l.cos_inner, l.cos_outer);
    }
    s.contribution = brdf * l.color * (cos_x * atten);
    return s;
}

// How many samples a light takes: area lights `area_samples`, the others one.
GRID_FN uint light_sample_count(GpuLight l, uint area_samples) {
    return l.kind == k_light_area ? area_samples : 1u;
}

// The 2D point of sample i of n: the first side² samples (side = floor(sqrt(n))) are jittered over a
// side x side grid, any others uniform, so every sample is uniform over the square (unbiased) and square
// counts are fully stratified. Integer square root by counting, exact on every device.
GRID_FN vec2 stratified_sample(uint i, uint n, uint key) {
    uint side = 1u;
    while ((side + 1u) * (side + 1u) <= n) side = side + 1u;
    uint h = hash2(key, i);
    float jx = u32_to_unit(h);
    float jy = u32_to_unit(pcg_hash(h));
    if (i >= side * side) return vec2(jx, jy);
    uint cx = i % side;
    uint cy = i / side;
    return vec2((float(cx) + jx) / float(side), (float(cy) + jy) / float(side));
}

// Shadow-ray origin: the surface point pushed off the surface along the normal, on the light's side.
GRID_FN vec3 offset_ray_origin(vec3 x, vec3 n, vec3 dir, float epsilon) {
    return x + (dot(n, dir) >= 0.0f ? n : -n) * epsilon;
}

// The shadow ray of light sample s taken at x (n: the normal the origin moves off along): from just off the
// surface to just short of the sampled point, or without end for a directional light.
GRID_FN Ray light_shadow_ray(LightSample s, vec3 x, vec3 n, float epsilon) {
    float tmax = s.distance >= k_infinite_distance ? k_infinite_distance : s.distance - epsilon;
    return make_ray(offset_ray_origin(x, n, s.direction, epsilon), 0.0f, s.direction, tmax);
}

// The shadow ray from x toward the point y (a VPL): from just off the surface at x to 2 epsilon short of y.
GRID_FN Ray point_shadow_ray(vec3 x, vec3 n, vec3 y, float epsilon) {
    vec3 to_y = y - x;
    float d = length(to_y);
    vec3 dir = to_y / d;
    return make_ray(offset_ray_origin(x, n, dir, epsilon), 0.0f, dir, d - 2.0f * epsilon);
}

GRID_SHARED_END
#endif
