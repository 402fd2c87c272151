#version 460
#extension GL_GOOGLE_include_directive : require
// lgh-update-slots, last step (issue D1): the header's light ranges for lights by slot (render/lgh/storage.h):
// every slot in use is drawn (empty ones are skipped by the splat), light_first 0 (a light's interleave tile follows
// its slot), light_count a level's stored vertices. Slots used up: the update is void (overflow, rebuilt). And the
// free-slot count back to 0 when lgh/update_slots.comp took it below.
#define LGH_HEADER_WRITE
layout(local_size_x = 1) in;
#include "lgh/common.glsl"
#include "lgh/update_status.glsl"

layout(push_constant, scalar) uniform Push {
    uint64_t status;
    uint capacity;
} pc;

void main() {
    UintRef status = UintRef(pc.status);
    // Taking free slots took the free count below 0 when there were fewer than new vertices.
    if (int(status.v[k_status_free]) < 0) status.v[k_status_free] = 0u;
    hdr.lights = min(status.v[k_status_slots_used], pc.capacity);
    if ((status.v[k_status_word] & k_status_slots_full) != 0u) hdr.overflow = 1u;
    for (uint l = 1u; l <= k_lgh_max_levels; ++l) {
        hdr.level[l - 1u].light_first = 0u;
        hdr.level[l - 1u].light_count = l <= hdr.levels ? hdr.level[l - 1u].count : 0u;
    }
}
