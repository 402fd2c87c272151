// The dynamic update's status buffer (issue D1; render/lgh/update.h names the flags k_update_*): word 0 the
// update's flags, cleared by each update with words 1..3; kept from update to update (set by the first update after
// a build): word 4 the vertex slots handed out (the build's vertex count at first), word 5 the free slots listed in
// the free-slot buffer (slots of vanished vertices, reused before new ones).
#ifndef LGH_UPDATE_STATUS_GLSL
#define LGH_UPDATE_STATUS_GLSL
const uint k_status_word = 0u;
const uint k_status_slots_used = 4u;
const uint k_status_free = 5u;
const uint k_status_outside_root = 1u;
const uint k_status_unknown_removal = 2u;
const uint k_status_layout_changed = 4u;
const uint k_status_grid_refused = 8u;
const uint k_status_slots_full = 16u;
#endif
