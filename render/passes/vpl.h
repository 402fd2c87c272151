// VPLs on the GPU: the persistent VPL buffer, regenerated (light paths -> slots -> compaction) only when its
// inputs changed (geometry, emitters or their lights, the VPL settings) and otherwise imported from the frame
// that made it (DESIGN.md §5).
#pragma once
#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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

    // Persistent slot and flag buffers (the dynamic LGH update, setting lgh.update): the uncompacted slots are kept
    // across frames, so one emitter's paths can be traced again into its slot range while the others stay, and its
    // old and new slots feed the update. Without them (the default) the slots are transient.
    rt::Status reserve_slots(vk::Context& ctx, uint32_t slots);
    void release_slots();
    bool has_slots() const { return bool(slots_); }
    const vk::Buffer& slots() const { return slots_; }
    const vk::Buffer& flags() const { return flags_; }
    graph::ResourceState slots_state, flags_state;
    // Per emitter, what its slots were traced from (the GpuEmitter and its light's GpuLight, as bytes); a slot
    // layout (emitter count, path and slot ranges) that differs means every emitter is traced again.
    std::vector<std::string> emitter_keys;

    VplInputs inputs;                    // of the VPLs in the buffer
    graph::ResourceState vpl_state, count_state;  // carried from the frame that last touched them
    uint32_t host_count = 0;             // read back after the generating frame (0 = not known yet)
    uint32_t host_overflow = 0;
    bool host_count_known = false;

private:
    vk::Buffer vpls_, count_, emitters_, slots_, flags_;
    uint32_t capacity_ = 0;
};

struct VplHandles {
    BufferHandle vpls;    // "vpls": shared::Vpl[capacity], the first `count` valid
    BufferHandle count;   // "vpls.count": {uint vpl_count; uint overflow}
    bool generated = false;   // this frame regenerates them (else imported)
    uint32_t capacity = 0;
    // Only some emitters traced again (add_vpls' `only`): their old and new slots, shared::Vpl[changed_slots]
    // each, in the same order (new slot i replaces old slot i; empty slots hold invalid VPLs).
    bool partial = false;
    BufferHandle removed, added;
    uint32_t changed_slots = 0;
    BufferHandle slots, flags;   // the last versions (persistent slots: their states carry over to the next frame)
};

VplInputs vpl_inputs_of(const FrameSnapshot& snap);

// Adds "vpl-generate" + "vpl-compact" when `regenerate`, else imports last frame's VPLs. With `only` (the
// storage has persistent slots): traces the paths of those emitters only, after "vpl-save" copied their old
// slots aside, and "vpl-changed" copies their new slots out (VplHandles::removed, ::added).
rt::Result<VplHandles> add_vpls(graph::FrameGraph& g, PassEnv& env, const VplPlan& plan, VplStorage& storage,
                                bool regenerate, BufferHandle& counters, const std::vector<uint32_t>* only = nullptr);
// What each emitter of `plan` traces its slots from: its GpuEmitter and its light's GpuLight, as bytes.
std::vector<std::string> emitter_keys_of(const VplPlan& plan, const FrameSnapshot& snap);
// The emitters whose keys (emitter_keys_of this frame's plan) differ from what VplStorage::emitter_keys says their
// slots were traced from, or nullopt when every emitter must be traced (another slot layout, or no persistent
// slots).
std::optional<std::vector<uint32_t>> changed_emitters(const std::vector<std::string>& keys, const VplStorage& storage);

}  // namespace render::passes
