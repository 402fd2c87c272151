// A simple device-memory sub-allocator (Debian has no VMA): 64 MiB blocks per memory type and resource
// kind (linear buffers and optimal-tiling images never share a block, so bufferImageGranularity never
// matters), first-fit free lists, and a dedicated allocation for anything larger than a quarter block.
#pragma once
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <map>
#include <vector>

#include "runtime/error.h"

namespace render::vk {

class Context;

enum class MemoryUsage {
    gpu,       // device-local (mapped too where the device allows it, as on lavapipe)
    upload,    // host-visible, written by the CPU
    readback,  // host-visible, host-cached, read by the CPU
};

enum class ResourceKind { buffer, image };

struct Allocation {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    VkDeviceSize offset = 0;
    VkDeviceSize size = 0;
    void* mapped = nullptr;     // host pointer of this allocation, or null when not host-visible
    uint32_t memory_type = 0;
    int block = -1;             // -1: dedicated
    explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

struct MemoryStats {
    VkDeviceSize device_bytes = 0;  // VkDeviceMemory allocated
    VkDeviceSize used_bytes = 0;    // handed out to resources
    uint32_t device_allocations = 0;
};

class Allocator {
public:
    explicit Allocator(Context& ctx);
    ~Allocator();
    Allocator(const Allocator&) = delete;
    Allocator& operator=(const Allocator&) = delete;

    rt::Result<Allocation> allocate(const VkMemoryRequirements& req, MemoryUsage usage, ResourceKind kind);
    void free(const Allocation& a);
    MemoryStats stats() const { return stats_; }
    // What allocate() charges to used_bytes for a resource whose requirements say `size` bytes.
    static VkDeviceSize charged_bytes(VkDeviceSize size) { return (size + 15) / 16 * 16; }

    static constexpr VkDeviceSize k_block_size = 64ull << 20;

private:
    struct Block {
        VkDeviceMemory memory = VK_NULL_HANDLE;
        VkDeviceSize size = 0;
        uint32_t memory_type = 0;
        ResourceKind kind = ResourceKind::buffer;
        void* mapped = nullptr;
        std::map<VkDeviceSize, VkDeviceSize> free;  // offset -> size, coalesced
        VkDeviceSize used = 0;
    };
    rt::Result<uint32_t> pick_type(uint32_t type_bits, MemoryUsage usage) const;
    rt::Result<VkDeviceMemory> allocate_memory(VkDeviceSize size, uint32_t type, void** mapped);

    Context& ctx_;
    VkPhysicalDeviceMemoryProperties props_{};
    std::vector<Block> blocks_;
    MemoryStats stats_;
};

}  // namespace render::vk
