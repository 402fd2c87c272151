#include "render/vk/buffer.h"

#include "render/vk/check.h"
#include "render/vk/context.h"

namespace render::vk {

namespace {

VkBufferCreateInfo buffer_create_info(const BufferDesc& desc) {
    VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    ci.size = desc.size;
    // Every buffer can be copied to and from (uploads, readback for the tests and the CPU mirror) and has a
    // device address (shaders that chase pointers).
    ci.usage = desc.usage | VK_BUFFER_USAGE_TRANSFER_SRC_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
               VK_BUFFER_USAGE_SHADER_DEVICE_ADDRESS_BIT;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    return ci;
}

}  // namespace

rt::Result<VkDeviceSize> buffer_memory_bytes(Context& ctx, const BufferDesc& desc) {
    if (desc.size == 0) return rt::Error{rt::str("buffer '", desc.name, "': size 0")};
    const VkBufferCreateInfo ci = buffer_create_info(desc);
    VkDeviceBufferMemoryRequirements q{VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
    q.pCreateInfo = &ci;
    VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
    vkGetDeviceBufferMemoryRequirements(ctx.device(), &q, &req);
    return Allocator::charged_bytes(req.memoryRequirements.size);
}

rt::Result<Buffer> Buffer::create(Context& ctx, const BufferDesc& desc) {
    if (desc.size == 0) return rt::Error{rt::str("buffer '", desc.name, "': size 0")};
    Buffer b;
    b.ctx_ = &ctx;
    b.size_ = desc.size;
    b.name_ = desc.name;
    const VkBufferCreateInfo ci = buffer_create_info(desc);
    VK_CHECK(vkCreateBuffer(ctx.device(), &ci, nullptr, &b.buffer_));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device(), b.buffer_, &req);
    auto alloc = ctx.allocator().allocate(req, desc.memory, ResourceKind::buffer);
    if (!alloc)
        return rt::Error{rt::str("buffer '", desc.name, "' (", desc.size, " bytes): ", alloc.error().message)};
    b.alloc_ = *alloc;
    VK_CHECK(vkBindBufferMemory(ctx.device(), b.buffer_, b.alloc_.memory, b.alloc_.offset));
    VkBufferDeviceAddressInfo ai{VK_STRUCTURE_TYPE_BUFFER_DEVICE_ADDRESS_INFO};
    ai.buffer = b.buffer_;
    b.address_ = vkGetBufferDeviceAddress(ctx.device(), &ai);
    if (!desc.name.empty()) ctx.set_name(b.buffer_, desc.name);
    return b;
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
    if (this != &o) {
        reset();
        ctx_ = o.ctx_;
        buffer_ = o.buffer_;
        size_ = o.size_;
        address_ = o.address_;
        alloc_ = o.alloc_;
        name_ = std::move(o.name_);
        o.buffer_ = VK_NULL_HANDLE;
        o.alloc_ = {};
        o.ctx_ = nullptr;
    }
    return *this;
}

void Buffer::reset() {
    if (ctx_ && buffer_) {
        vkDestroyBuffer(ctx_->device(), buffer_, nullptr);
        ctx_->allocator().free(alloc_);
    }
    buffer_ = VK_NULL_HANDLE;
    alloc_ = {};
    size_ = 0;
}

rt::Status upload(Context& ctx, Buffer& dst, const void* data, VkDeviceSize size, VkDeviceSize offset) {
    if (size == 0) return {};
    if (offset + size > dst.size())
        return rt::Error{rt::str("upload of ", size, " bytes at ", offset, " overflows buffer '", dst.name(), "' (",
                                 dst.size(), " bytes)")};
    if (dst.mapped()) {
        std::memcpy(static_cast<char*>(dst.mapped()) + offset, data, size);
        return {};
    }
    GL_TRY_ASSIGN(Buffer staging, Buffer::create(ctx, {size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::upload,
                                                       "staging-upload"}));
    std::memcpy(staging.mapped(), data, size);
    return ctx.submit([&](VkCommandBuffer cmd) {
        VkBufferCopy region{0, offset, size};
        vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
    }, "upload");
}

rt::Status download(Context& ctx, const Buffer& src, void* data, VkDeviceSize size, VkDeviceSize offset) {
    if (size == 0) return {};
    if (offset + size > src.size())
        return rt::Error{rt::str("download of ", size, " bytes at ", offset, " overflows buffer '", src.name(), "' (",
                                 src.size(), " bytes)")};
    if (src.mapped()) {
        std::memcpy(data, static_cast<const char*>(src.mapped()) + offset, size);
        return {};
    }
    GL_TRY_ASSIGN(Buffer staging, Buffer::create(ctx, {size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::readback,
                                                       "staging-readback"}));
    GL_TRY(ctx.submit([&](VkCommandBuffer cmd) {
        VkBufferCopy region{offset, 0, size};
        vkCmdCopyBuffer(cmd, src.handle(), staging.handle(), 1, &region);
    }, "readback"));
    std::memcpy(data, staging.mapped(), size);
    return {};
}

rt::Result<Buffer> create_buffer_with_data(Context& ctx, BufferDesc desc, const void* data, VkDeviceSize size) {
    desc.size = size;
    GL_TRY_ASSIGN(Buffer b, Buffer::create(ctx, desc));
    GL_TRY(upload(ctx, b, data, size));
    return b;
}

}  // namespace render::vk
