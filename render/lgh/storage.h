// The persistent LGH, owned by the renderer and imported into each frame's graph: the header, the occupancy
// bitmap and its ranks, the stored vertices' keys and raw sums, and the GridLight instance buffer. A frame whose
// VPLs changed rebuilds it (add_lgh_build) or updates it (render/lgh/update.h); otherwise the frame imports it as it
// is (import_lgh).
//
// Memory scales with the occupied vertices, not the dense grids: per stored vertex 4 B key + 80 B raw sums
// (160 B fixed point) + 64 B GridLight + 4 B slot; the dense part is the bitmap and its ranks, 2 x 1 bit per dense
// vertex. Buffer layouts (all arrays reached by device address, see shaders/lgh/common.glsl):
//   header  shared::LghHeader
//   bits    uint[total_words + 1]    levels' occupancy, concatenated: level-1 cells, then levels 1..L
//   ranks   uint[total_words + 1]    exclusive prefix popcount of bits (ranks[total_words] = all set bits)
//   keys    uint[vertices]           packed grid coordinates (shared::lgh_pack_vertex), storage order
//   sums    shared::LghSums[vertices] (LghFixed in fixed point), s0..s4 per vertex (shaders/shared/lgh.h)
//   lights  shared::GridLight[vertices], header.lights of them valid, level by level
//   slots   uint[vertices]           after an update only: where vertex i's sums and light are (below)
// A build stores vertex i's sums at i and compacts the lights of the emitting vertices, level by level. A dynamic
// update keeps every vertex where it was ("by slot": vertex i's sums and its light at slots[i]; the slot of a
// vanished vertex holds an empty light until a new vertex takes it), so that a change rewrites only the vertices it
// touches; the read_* functions return the contents as a build lays them out either way.
#pragma once
#include <string>
#include <vector>

#include "render/graph/graph.h"
#include "render/lgh/params.h"
#include "render/vk/buffer.h"
#include "shared/lgh.h"
#include "shared/lgh_fixed.h"

namespace render::vk {
class Context;
}

namespace render::lgh {

// The LGH's resources as graph handles (the versions the last pass of a build wrote, or the imports).
struct LghHandles {
    graph::BufferHandle header, lights, sums, keys, bits, ranks, slots;
    uint32_t light_capacity = 0;   // grid lights `lights` holds room for (the storage's vertex capacity)
    bool rebuilt = false;          // built this frame (false: imported as last frame left it, or updated)
    bool updated = false;          // updated in place this frame (render/lgh/update.h)
};

// Bytes an LghStorage of this capacity allocates (what LghStorage::bytes() reports after reserve()), without
// allocating: for memory budgets (e.g. 10M VPLs within 1 GiB, bench lgh-build).
uint64_t lgh_storage_bytes(const LghCapacity& capacity);

class LghStorage {
public:
    LghStorage() = default;
    static rt::Result<LghStorage> create(vk::Context& ctx, const LghCapacity& capacity);
    // Reallocates when the capacity differs (the contents are then lost: built() becomes false).
    rt::Status reserve(vk::Context& ctx, const LghCapacity& capacity);

    const LghCapacity& capacity() const { return capacity_; }
    // Prefix of the graph names of its buffers ("lgh.header" -> "<prefix>lgh.header") and of the build's
    // transient buffers: "" for the VPLs' hierarchy, "many." for the many-light one. Set before reserve().
    void set_name_prefix(std::string prefix) { prefix_ = std::move(prefix); }
    const std::string& name_prefix() const { return prefix_; }
    BitmapLayout layout() const { return bitmap_layout(capacity_.max_levels); }
    // A build has been executed into these buffers (set by end_frame() after a build, cleared by reserve()).
    bool built() const { return built_; }
    uint64_t bytes() const;   // all persistent buffers
    // Whether it can hold the hierarchy of `vpls` VPLs accumulated as `acc` without a reserve().
    bool holds(uint32_t vpls, Accumulation acc) const {
        return header_ && capacity_.vpls >= vpls && capacity_.accumulation == acc;
    }
    // Device memory its buffers hold; and what they will hold after reserve(capacity) (asked of the driver,
    // nothing allocated): for the memory budget.
    uint64_t memory_bytes() const;
    rt::Result<uint64_t> memory_bytes_after(vk::Context& ctx, const LghCapacity& capacity) const;

    // Imports every buffer into `graph` under "lgh.*" names, in the state the last frame left it.
    LghHandles import_into(graph::FrameGraph& graph);
    // After the frame executed: keeps the buffers' final states for the next frame's imports; `rebuilt` marks
    // the contents valid.
    void end_frame(const graph::FrameGraph& graph, bool rebuilt);

    // Host reads after a frame (waited for), as a build lays the hierarchy out (after an update too): keys, sums and
    // the emitting vertices' lights in storage order, a light's `vertex` its storage index. read_header is the
    // header as it is (after an update its light ranges describe the lights by slot: build_light_ranges gives a
    // build's for read_lights' lights); read_instance_lights the instance buffer as the splat reads it.
    rt::Result<shared::LghHeader> read_header(vk::Context& ctx) const;
    rt::Result<std::vector<shared::GridLight>> read_lights(vk::Context& ctx, const shared::LghHeader& h) const;
    rt::Result<std::vector<shared::GridLight>> read_instance_lights(vk::Context& ctx, const shared::LghHeader& h) const;
    rt::Result<std::vector<shared::LghSums>> read_sums(vk::Context& ctx, const shared::LghHeader& h) const;   // float32
    rt::Result<std::vector<shared::LghFixed>> read_fixed(vk::Context& ctx, const shared::LghHeader& h) const; // fixed64
    rt::Result<std::vector<uint32_t>> read_keys(vk::Context& ctx, const shared::LghHeader& h) const;
    rt::Result<std::vector<uint32_t>> read_slots(vk::Context& ctx, const shared::LghHeader& h) const;  // i after a build
    shared::LghHeader build_light_ranges(shared::LghHeader h, const std::vector<shared::GridLight>& lights) const;
    // Whether the last frame that wrote it was an update (vertices by slot) rather than a build.
    bool by_slot() const { return by_slot_; }

    // After a build: if it overflowed the vertex capacity, or used under 40 % of it, reallocates for what it
    // needed (+10 %) and returns true: the contents are gone, rebuild. Returns false when the storage fits.
    rt::Result<bool> fit(vk::Context& ctx, const shared::LghHeader& h);

    // Exchanges the slots buffer with `other` (same size) and their graph states, after an update's frame: the update
    // writes the new layout's slots into a second buffer (render/lgh/update.h). The storage is by slot from then on.
    void swap_slots(vk::Buffer& other, graph::ResourceState& other_state);

    const vk::Buffer& header() const { return header_; }
    const vk::Buffer& bits() const { return bits_; }
    const vk::Buffer& ranks() const { return ranks_; }
    const vk::Buffer& keys() const { return keys_; }
    const vk::Buffer& sums() const { return sums_; }
    const vk::Buffer& lights() const { return lights_; }
    const vk::Buffer& slots() const { return slots_; }

private:
    LghCapacity capacity_;
    std::string prefix_;
    vk::Buffer header_, bits_, ranks_, keys_, sums_, lights_, slots_;
    graph::ResourceState states_[7];
    graph::BufferHandle handles_[7];
    bool built_ = false;
    bool by_slot_ = false;
};

}  // namespace render::lgh
