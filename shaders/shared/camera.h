// The camera: primary rays through pixel centres and reprojection, shared by the G-buffer resolve on the
// GPU and the CPU mirror's primary rays, so both shade the same points.
#ifndef GRID_SHARED_CAMERA_H
#define GRID_SHARED_CAMERA_H
#include "lang.h"

GRID_SHARED_BEGIN

struct GpuCamera {
    mat4 view_proj;        // world -> clip (Vulkan: y down, depth [0, 1])
    mat4 inv_view_proj;    // clip -> world
    mat4 prev_view_proj;   // last frame's world -> clip
    vec3 position;         // world
    float pad0;
    vec2 size;             // output size in pixels
    float z_near;
    float z_far;
};

// The world-space direction (not normalised) from the camera through the centre of `pixel`.
GRID_FN vec3 camera_ray_direction(GpuCamera cam, vec2 pixel_center) {
    vec2 ndc = vec2(pixel_center.x / cam.size.x * 2.0f - 1.0f, pixel_center.y / cam.size.y * 2.0f - 1.0f);
    vec4 far_point = cam.inv_view_proj * vec4(ndc.x, ndc.y, 1.0f, 1.0f);
    vec3 p = vec3(far_point.x, far_point.y, far_point.z) / far_point.w;
    return p - cam.position;
}

// Where a world position was on screen last frame (pixel coordinates), using the previous view-projection.
GRID_FN vec2 reproject(GpuCamera cam, vec3 prev_world_position) {
    vec4 c = cam.prev_view_proj * vec4(prev_world_position.x, prev_world_position.y, prev_world_position.z, 1.0f);
    vec2 ndc = vec2(c.x, c.y) / c.w;
    return vec2((ndc.x * 0.5f + 0.5f) * cam.size.x, (ndc.y * 0.5f + 0.5f) * cam.size.y);
}

// Depth along the view axis of a world position (clip w of a perspective projection): the temporal filter compares
// last frame's value, kept in its history, with the one the current motion predicts.
GRID_FN float view_depth(mat4 view_proj, vec3 world_position) {
    vec4 c = view_proj * vec4(world_position.x, world_position.y, world_position.z, 1.0f);
    return c.w;
}

GRID_SHARED_END
#endif
