// The GPU memory budget (issue R1): what a frame needs in device memory, estimated before it is allocated, and
// the check against `gpu.memory_budget` (MiB; 0 = the device's largest device-local heap).
//
// The renderer checks twice, each time before the memory it counts is allocated:
//   1. before anything of the frame is allocated or uploaded: the storage the settings size (VPLs, LGH, the
//      many-light hierarchy, temporal history), asked of the driver for the sizes this frame will reserve,
//      plus what is resident already (scene, BVH, counters, last frame's transient images);
//   2. after the frame graph is compiled and before it executes: everything resident (the scene now uploaded,
//      the storage now reserved) plus the transient images and buffers of this frame's plan, less the pooled
//      transients this frame does not reuse.
// Over the budget, the frame is not started and the error names the budget, the need and the largest resources.
// Memory is counted as the allocator charges it (the driver's memory requirements, 16-byte aligned); the
// allocator's 64 MiB blocks round the device allocations up beyond that (render/vk/memory.h).
#pragma once
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "runtime/error.h"

namespace rt {
class Settings;
}

namespace render::graph {
struct Plan;
struct PhysicalSlot;
}
namespace render::vk {
class Context;
}

namespace render {

struct MemoryItem {
    std::string resource;   // "vpls", "lgh", "transient images and buffers", ...
    uint64_t bytes = 0;
};

class MemoryEstimate {
public:
    void add(std::string resource, uint64_t bytes);
    uint64_t total() const;
    const std::vector<MemoryItem>& items() const { return items_; }
    uint64_t bytes(std::string_view resource) const;   // 0 when absent

private:
    std::vector<MemoryItem> items_;
};

// The budget in bytes: gpu.memory_budget MiB, or `heap_bytes` when the setting is 0.
uint64_t memory_budget_bytes(const rt::Settings& settings, uint64_t heap_bytes);

// An error when the estimate is over the budget: "gpu.memory_budget: <stage> needs X MiB of device memory, over
// the budget of Y MiB (...): largest <resource> A MiB, ...; the frame was not started".
rt::Status check_memory_budget(const MemoryEstimate& estimate, uint64_t budget, const rt::Settings& settings,
                               std::string_view stage);

// Device memory the transient images and buffers of a plan take (one object per physical slot), from the driver's
// memory requirements, nothing allocated. The driver is asked once per distinct resource description: a frame
// like the last one asks nothing and allocates nothing on the host.
class TransientSizes {
public:
    rt::Result<uint64_t> total(vk::Context& ctx, const graph::Plan& plan);
    // One item per slot, named after the first resource that uses it ("gbuffer.position (transient)").
    rt::Result<std::vector<MemoryItem>> items(vk::Context& ctx, const graph::Plan& plan);

private:
    rt::Result<uint64_t> slot_bytes(vk::Context& ctx, const graph::PhysicalSlot& slot);
    std::map<std::tuple<int, uint64_t, int, uint32_t, uint32_t, uint32_t>, uint64_t> bytes_;
};

}  // namespace render
