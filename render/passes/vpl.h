// VPLs on the GPU: the persistent VPL buffer, regenerated (light paths -> slots -> compaction) only when its
// inputs changed (geometry, emitters or their lights, the VPL settings) and otherwise imported from the frame
// that made it (DESIGN.md §5).
#pragma once
#include <algorithm>
#include <cstdint>

#include "render/passes/pass_env.h"
#include "render/vk/buffer.h"
#include "render/vpl_plan.h"

namespace render::passes {

// What the VPLs were generated from; equal keys mean the VPL buffer is still valid.
struct VplInputs {
    uint64_t geometry_version = ~0ull, emitter_version = ~0ull;
    long long vpl_count = -1, seed = -1;
    friend bool operator==(const VplInputs&, const VplInputs&) = default;
};

class VplStorage {
public:
    // Makes room for `capacity` VPLs (keeps the buffers when they are large enough).
    rt::Status reserve(vk::Context& ctx, uint32_t capacity);
    const vk::Buffer& vpls() const { return vpls_; }
    const vk::Buffer& count() const { return count_; }   // {uint vpl_count; uint overflow}
    const vk::Buffer& emitters() const { return emitters_; }
    // Uploads the frame's emitter table (growing its buffer as needed).
    rt::Status set_emitters(vk::Context& ctx, const std::vector<shared::GpuEmitter>& emitters);
    uint32_t capacity() const { return capacity_; }
    // Device memory its buffers hold; and what they will hold after reserve(capacity) and set_emitters() with
    // `emitters` entries (asked of the driver, nothing allocated): for the memory budget.
    uint64_t memory_bytes() const;
    uint32_t capacity_after(uint32_t capacity) const {   // capacity() after reserve(capacity)
        return vpls_ && capacity_ >= std::max<uint32_t>(capacity, 1) ? capacity_ : std::max<uint32_t>(capacity, 1);
    }
    rt::Result<uint64_t> memory_bytes_after(vk::Context& ctx, uint32_t capacity, size_t emitters) const;

    // No paths to trace: the buffer holds zero VPLs made from `in`.
    rt::Status set_empty(vk::Context& ctx, const VplInputs& in);

    VplInputs inputs;                    // of the VPLs in the buffer
    graph::ResourceState vpl_state, count_state;  // carried from the frame that last touched them
    uint32_t host_count = 0;             // read back after the generating frame (0 = not known yet)
    uint32_t host_overflow = 0;
    bool host_count_known = false;

private:
    vk::Buffer vpls_, count_, emitters_;
    uint32_t capacity_ = 0;
};

struct VplHandles {
    BufferHandle vpls;    // "vpls": shared::Vpl[capacity], the first `count` valid
    BufferHandle count;   // "vpls.count": {uint vpl_count; uint overflow}
    bool generated = false;   // this frame regenerates them (else imported)
    uint32_t capacity = 0;
};

VplInputs vpl_inputs_of(const FrameSnapshot& snap);

// Adds "vpl-generate" + "vpl-compact" when `regenerate`, else imports last frame's VPLs.
rt::Result<VplHandles> add_vpls(graph::FrameGraph& g, PassEnv& env, const VplPlan& plan, VplStorage& storage,
                                bool regenerate, BufferHandle& counters);

}  // namespace render::passes
