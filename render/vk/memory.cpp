#include "render/vk/memory.h"

#include "render/vk/check.h"
#include "render/vk/context.h"

namespace render::vk {
namespace {

VkDeviceSize align_up(VkDeviceSize v, VkDeviceSize a) { return (v + a - 1) / a * a; }

}  // namespace

Allocator::Allocator(Context& ctx) : ctx_(ctx) {
    vkGetPhysicalDeviceMemoryProperties(ctx.physical_device(), &props_);
}

Allocator::~Allocator() {
    for (Block& b : blocks_)
        if (b.memory) vkFreeMemory(ctx_.device(), b.memory, nullptr);
}

rt::Result<uint32_t> Allocator::pick_type(uint32_t type_bits, MemoryUsage usage) const {
    VkMemoryPropertyFlags required = 0, preferred = 0;
    switch (usage) {
    case MemoryUsage::gpu: preferred = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUsage::upload:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        break;
    case MemoryUsage::readback:
        required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
        preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
        break;
    }
    int best = -1;
    for (uint32_t i = 0; i < props_.memoryTypeCount; ++i) {
        if (!(type_bits & (1u << i))) continue;
        VkMemoryPropertyFlags f = props_.memoryTypes[i].propertyFlags;
        if ((f & required) != required) continue;
        if ((f & preferred) == preferred) return i;
        if (best < 0) best = static_cast<int>(i);
    }
    if (best < 0) return rt::Error{rt::str("no Vulkan memory type fits (type bits 0x", std::hex, type_bits, ")")};
    return static_cast<uint32_t>(best);
}

rt::Result<VkDeviceMemory> Allocator::allocate_memory(VkDeviceSize size, uint32_t type, void** mapped) {
    VkMemoryAllocateFlagsInfo flags{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_FLAGS_INFO};
    flags.flags = VK_MEMORY_ALLOCATE_DEVICE_ADDRESS_BIT;
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.pNext = &flags;
    ai.allocationSize = size;
    ai.memoryTypeIndex = type;
    VkDeviceMemory mem = VK_NULL_HANDLE;
    VK_CHECK(vkAllocateMemory(ctx_.device(), &ai, nullptr, &mem));
    *mapped = nullptr;
    const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    if ((props_.memoryTypes[type].propertyFlags & host) == host) {
        VkResult r = vkMapMemory(ctx_.device(), mem, 0, VK_WHOLE_SIZE, 0, mapped);
        if (r != VK_SUCCESS) {
            vkFreeMemory(ctx_.device(), mem, nullptr);
            return vk_error("vkMapMemory", r, __FILE__, __LINE__);
        }
    }
    stats_.device_bytes += size;
    stats_.device_allocations++;
    return mem;
}

rt::Result<Allocation> Allocator::allocate(const VkMemoryRequirements& req, MemoryUsage usage, ResourceKind kind) {
    GL_TRY_ASSIGN(uint32_t type, pick_type(req.memoryTypeBits, usage));
    const VkDeviceSize size = charged_bytes(req.size);
    Allocation a;
    a.memory_type = type;
    a.size = size;
    if (size > k_block_size / 4) {
        void* mapped = nullptr;
        GL_TRY_ASSIGN(a.memory, allocate_memory(size, type, &mapped));
        a.mapped = mapped;
        stats_.used_bytes += size;
        return a;
    }
    for (int pass = 0; pass < 2; ++pass) {
        for (size_t bi = 0; bi < blocks_.size(); ++bi) {
            Block& b = blocks_[bi];
            if (!b.memory || b.memory_type != type || b.kind != kind) continue;
            for (auto it = b.free.begin(); it != b.free.end(); ++it) {
                VkDeviceSize start = align_up(it->first, req.alignment);
                VkDeviceSize end = it->first + it->second;
                if (start + size > end) continue;
                VkDeviceSize free_off = it->first;
                b.free.erase(it);
                if (start > free_off) b.free[free_off] = start - free_off;
                if (end > start + size) b.free[start + size] = end - (start + size);
                b.used += size;
                a.memory = b.memory;
                a.offset = start;
                a.block = static_cast<int>(bi);
                a.mapped = b.mapped ? static_cast<char*>(b.mapped) + start : nullptr;
                a.size = size;
                stats_.used_bytes += size;
                return a;
            }
        }
        if (pass == 0) {
            Block nb;
            nb.size = k_block_size;
            nb.memory_type = type;
            nb.kind = kind;
            GL_TRY_ASSIGN(nb.memory, allocate_memory(nb.size, type, &nb.mapped));
            nb.free[0] = nb.size;
            bool reused = false;
            for (Block& b : blocks_)
                if (!b.memory) { b = std::move(nb); reused = true; break; }
            if (!reused) blocks_.push_back(std::move(nb));
        }
    }
    return rt::Error{"device memory sub-allocation failed"};
}

void Allocator::free(const Allocation& a) {
    if (!a.memory) return;
    stats_.used_bytes -= a.size;
    if (a.block < 0) {
        vkFreeMemory(ctx_.device(), a.memory, nullptr);
        stats_.device_bytes -= a.size;
        stats_.device_allocations--;
        return;
    }
    Block& b = blocks_[a.block];
    b.used -= a.size;
    auto [it, inserted] = b.free.emplace(a.offset, a.size);
    (void)inserted;
    // Coalesce with the next and previous free ranges.
    auto next = std::next(it);
    if (next != b.free.end() && it->first + it->second == next->first) {
        it->second += next->second;
        b.free.erase(next);
    }
    if (it != b.free.begin()) {
        auto prev = std::prev(it);
        if (prev->first + prev->second == it->first) {
            prev->second += it->second;
            b.free.erase(it);
        }
    }
    // Give an empty block back, keeping one per type/kind to avoid churn.
    if (b.used == 0) {
        int same = 0;
        for (const Block& o : blocks_)
            if (o.memory && o.memory_type == b.memory_type && o.kind == b.kind) same++;
        if (same > 1) {
            vkFreeMemory(ctx_.device(), b.memory, nullptr);
            stats_.device_bytes -= b.size;
            stats_.device_allocations--;
            b = Block{};
        }
    }
}

}  // namespace render::vk
