#include "render/memory_budget.h"

#include <algorithm>
#include <cstdio>

#include "render/graph/plan.h"
#include "render/vk/buffer.h"
#include "render/vk/image.h"
#include "runtime/settings.h"

namespace render {
namespace {

constexpr double k_mib = 1024.0 * 1024.0;

std::string mib(uint64_t bytes) {
    char buf[32];
    if (bytes < (1u << 20)) std::snprintf(buf, sizeof buf, "%.1f KiB", double(bytes) / 1024.0);
    else std::snprintf(buf, sizeof buf, "%.1f MiB", double(bytes) / k_mib);
    return buf;
}

}  // namespace

void MemoryEstimate::add(std::string resource, uint64_t bytes) {
    for (MemoryItem& it : items_)
        if (it.resource == resource) {
            it.bytes += bytes;
            return;
        }
    items_.push_back({std::move(resource), bytes});
}

uint64_t MemoryEstimate::total() const {
    uint64_t t = 0;
    for (const MemoryItem& it : items_) t += it.bytes;
    return t;
}

uint64_t MemoryEstimate::bytes(std::string_view resource) const {
    for (const MemoryItem& it : items_)
        if (it.resource == resource) return it.bytes;
    return 0;
}

uint64_t memory_budget_bytes(const rt::Settings& settings, uint64_t heap_bytes) {
    const long long mib_setting = settings.integer("gpu.memory_budget");
    return mib_setting > 0 ? uint64_t(mib_setting) * uint64_t(k_mib) : heap_bytes;
}

rt::Status check_memory_budget(const MemoryEstimate& estimate, uint64_t budget, const rt::Settings& settings,
                               std::string_view stage) {
    const uint64_t total = estimate.total();
    if (total <= budget) return {};
    std::vector<MemoryItem> items = estimate.items();
    std::stable_sort(items.begin(), items.end(), [](const MemoryItem& a, const MemoryItem& b) { return a.bytes > b.bytes; });
    std::string largest;
    for (size_t i = 0; i < items.size() && i < 3; ++i) {
        if (items[i].bytes == 0) break;
        largest += rt::str(i ? ", " : "", items[i].resource, " ", mib(items[i].bytes));
    }
    const long long setting = settings.integer("gpu.memory_budget");
    const std::string why = setting > 0 ? rt::str("gpu.memory_budget = ", setting)
                                        : std::string("gpu.memory_budget = 0: the device's largest device-local heap");
    return rt::Error{rt::str("gpu.memory_budget: ", stage, " needs ", mib(total), " of device memory, over the budget of ",
                             mib(budget), " (", why, "); largest: ", largest,
                             "; the frame was not started (lower vpl.count or the image size, or raise gpu.memory_budget)")};
}

rt::Result<uint64_t> TransientSizes::slot_bytes(vk::Context& ctx, const graph::PhysicalSlot& slot) {
    const graph::ResourceKey& k = slot.key;
    const auto key = std::make_tuple(int(k.kind), uint64_t(k.size), int(k.format), k.width, k.height, k.usage);
    if (auto it = bytes_.find(key); it != bytes_.end()) return it->second;
    VkDeviceSize bytes = 0;
    if (k.kind == graph::ResourceKind::buffer) {
        GL_TRY_ASSIGN(bytes, vk::buffer_memory_bytes(ctx, {k.size, k.usage, vk::MemoryUsage::gpu, "transient"}));
    } else {
        GL_TRY_ASSIGN(bytes, vk::image_memory_bytes(ctx, {k.format, k.width, k.height, k.usage, "transient"}));
    }
    bytes_.emplace(key, uint64_t(bytes));
    return uint64_t(bytes);
}

rt::Result<uint64_t> TransientSizes::total(vk::Context& ctx, const graph::Plan& plan) {
    uint64_t total = 0;
    for (const graph::PhysicalSlot& slot : plan.slots) {
        GL_TRY_ASSIGN(const uint64_t b, slot_bytes(ctx, slot));
        total += b;
    }
    return total;
}

rt::Result<std::vector<MemoryItem>> TransientSizes::items(vk::Context& ctx, const graph::Plan& plan) {
    std::vector<MemoryItem> items;
    for (const graph::PhysicalSlot& slot : plan.slots) {
        GL_TRY_ASSIGN(const uint64_t b, slot_bytes(ctx, slot));
        items.push_back({(slot.resources.empty() ? std::string("slot") : plan.resources[slot.resources[0]].name) +
                             " (transient)",
                         b});
    }
    return items;
}

}  // namespace render
