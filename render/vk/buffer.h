// Buffers: RAII VkBuffer + sub-allocated memory, with upload and readback that work whether or not the
// memory is host-visible (direct copy on lavapipe, a staging copy on a discrete GPU).
#pragma once
#include <vulkan/vulkan_core.h>

#include <cstring>
#include <string>
#include <vector>

#include "render/vk/memory.h"
#include "runtime/error.h"

namespace render::vk {

class Context;

struct BufferDesc {
    VkDeviceSize size = 0;
    VkBufferUsageFlags usage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT;
    MemoryUsage memory = MemoryUsage::gpu;
    std::string name;
};

// Device memory a Buffer::create(ctx, desc) would hold, asked of the driver without creating the buffer
// (vkGetDeviceBufferMemoryRequirements): for memory budgets before allocation.
rt::Result<VkDeviceSize> buffer_memory_bytes(Context& ctx, const BufferDesc& desc);

class Buffer {
public:
    Buffer() = default;
    static rt::Result<Buffer> create(Context& ctx, const BufferDesc& desc);
    ~Buffer() { reset(); }
    Buffer(Buffer&& o) noexcept { *this = std::move(o); }
    Buffer& operator=(Buffer&& o) noexcept;
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    void reset();

    VkBuffer handle() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    VkDeviceSize memory_bytes() const { return alloc_.size; }   // device memory it holds (size, aligned)
    void* mapped() const { return alloc_.mapped; }
    VkDeviceAddress address() const { return address_; }
    const std::string& name() const { return name_; }
    explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }

private:
    Context* ctx_ = nullptr;
    VkBuffer buffer_ = VK_NULL_HANDLE;
    VkDeviceSize size_ = 0;
    VkDeviceAddress address_ = 0;
    Allocation alloc_;
    std::string name_;
};

// Copies host data into the buffer at `offset` (waits for completion when staging is needed).
rt::Status upload(Context& ctx, Buffer& dst, const void* data, VkDeviceSize size, VkDeviceSize offset = 0);
// Copies buffer contents back to the host. The caller has made prior GPU writes complete (e.g. submit waited).
rt::Status download(Context& ctx, const Buffer& src, void* data, VkDeviceSize size, VkDeviceSize offset = 0);

template <class T>
rt::Status upload_vector(Context& ctx, Buffer& dst, const std::vector<T>& v) {
    return upload(ctx, dst, v.data(), v.size() * sizeof(T));
}
template <class T>
rt::Result<std::vector<T>> download_vector(Context& ctx, const Buffer& src, size_t count) {
    std::vector<T> v(count);
    if (auto st = download(ctx, src, v.data(), count * sizeof(T)); !st) return std::move(st).error();
    return v;
}

// A buffer created and filled in one call (usage gets TRANSFER_DST added).
rt::Result<Buffer> create_buffer_with_data(Context& ctx, BufferDesc desc, const void* data, VkDeviceSize size);

}  // namespace render::vk
