#include "render/vk/image.h"

#include <cstring>

#include "render/vk/buffer.h"
#include "render/vk/check.h"
#include "render/vk/context.h"

namespace render::vk {

bool is_depth_format(VkFormat f) {
    return f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D16_UNORM || f == VK_FORMAT_X8_D24_UNORM_PACK32 ||
           f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

uint32_t format_texel_bytes(VkFormat f) {
    switch (f) {
    case VK_FORMAT_R32G32B32A32_SFLOAT:
    case VK_FORMAT_R32G32B32A32_UINT: return 16;
    case VK_FORMAT_R16G16B16A16_SFLOAT:
    case VK_FORMAT_R32G32_SFLOAT:
    case VK_FORMAT_R32G32_UINT: return 8;
    case VK_FORMAT_R32_SFLOAT:
    case VK_FORMAT_R32_UINT:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_R8G8B8A8_UNORM:
    case VK_FORMAT_R8G8B8A8_SRGB:
    case VK_FORMAT_B8G8R8A8_UNORM:
    case VK_FORMAT_B8G8R8A8_SRGB:
    case VK_FORMAT_R16G16_SFLOAT:
    case VK_FORMAT_A2B10G10R10_UNORM_PACK32: return 4;
    case VK_FORMAT_R16_SFLOAT: return 2;
    default: return 0;
    }
}

namespace {

VkImageCreateInfo image_create_info(const ImageDesc& desc) {
    VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    ci.imageType = VK_IMAGE_TYPE_2D;
    ci.format = desc.format;
    ci.extent = {desc.width, desc.height, 1};
    ci.mipLevels = 1;
    ci.arrayLayers = 1;
    ci.samples = VK_SAMPLE_COUNT_1_BIT;
    ci.tiling = VK_IMAGE_TILING_OPTIMAL;
    ci.usage = desc.usage | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
    ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    return ci;
}

}  // namespace

rt::Result<VkDeviceSize> image_memory_bytes(Context& ctx, const ImageDesc& desc) {
    if (desc.width == 0 || desc.height == 0)
        return rt::Error{rt::str("image '", desc.name, "': size ", desc.width, "x", desc.height)};
    const VkImageCreateInfo ci = image_create_info(desc);
    VkDeviceImageMemoryRequirements q{VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS};
    q.pCreateInfo = &ci;
    VkMemoryRequirements2 req{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
    vkGetDeviceImageMemoryRequirements(ctx.device(), &q, &req);
    return Allocator::charged_bytes(req.memoryRequirements.size);
}

rt::Result<Image> Image::create(Context& ctx, const ImageDesc& desc) {
    if (desc.width == 0 || desc.height == 0)
        return rt::Error{rt::str("image '", desc.name, "': size ", desc.width, "x", desc.height)};
    Image im;
    im.ctx_ = &ctx;
    im.format_ = desc.format;
    im.width_ = desc.width;
    im.height_ = desc.height;
    im.name_ = desc.name;
    im.aspect_ = is_depth_format(desc.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
    const VkImageCreateInfo ci = image_create_info(desc);
    VK_CHECK(vkCreateImage(ctx.device(), &ci, nullptr, &im.image_));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device(), im.image_, &req);
    auto alloc = ctx.allocator().allocate(req, MemoryUsage::gpu, ResourceKind::image);
    if (!alloc) return rt::Error{rt::str("image '", desc.name, "': ", alloc.error().message)};
    im.alloc_ = *alloc;
    VK_CHECK(vkBindImageMemory(ctx.device(), im.image_, im.alloc_.memory, im.alloc_.offset));
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = im.image_;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.format = desc.format;
    vi.subresourceRange = {im.aspect_, 0, 1, 0, 1};
    VK_CHECK(vkCreateImageView(ctx.device(), &vi, nullptr, &im.view_));
    if (!desc.name.empty()) {
        ctx.set_name(im.image_, desc.name);
        ctx.set_name(im.view_, desc.name);
    }
    return im;
}

Image& Image::operator=(Image&& o) noexcept {
    if (this != &o) {
        reset();
        ctx_ = o.ctx_;
        image_ = o.image_;
        view_ = o.view_;
        format_ = o.format_;
        width_ = o.width_;
        height_ = o.height_;
        aspect_ = o.aspect_;
        alloc_ = o.alloc_;
        name_ = std::move(o.name_);
        o.image_ = VK_NULL_HANDLE;
        o.view_ = VK_NULL_HANDLE;
        o.alloc_ = {};
        o.ctx_ = nullptr;
    }
    return *this;
}

void Image::reset() {
    if (ctx_ && image_) {
        vkDestroyImageView(ctx_->device(), view_, nullptr);
        vkDestroyImage(ctx_->device(), image_, nullptr);
        ctx_->allocator().free(alloc_);
    }
    image_ = VK_NULL_HANDLE;
    view_ = VK_NULL_HANDLE;
    alloc_ = {};
}

void transition(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image.handle();
    b.subresourceRange = {image.aspect(), 0, 1, 0, 1};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

rt::Result<std::vector<uint8_t>> download_image(Context& ctx, const Image& image, VkImageLayout layout,
                                                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access) {
    const uint32_t texel = format_texel_bytes(image.format());
    if (texel == 0) return rt::Error{rt::str("image '", image.name(), "': readback of this format is not supported")};
    const VkDeviceSize bytes = VkDeviceSize(texel) * image.width() * image.height();
    GL_TRY_ASSIGN(Buffer staging,
                  Buffer::create(ctx, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::readback, "image-readback"}));
    GL_TRY(ctx.submit([&](VkCommandBuffer cmd) {
        transition(cmd, image, layout, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, src_stage, src_access,
                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
        VkBufferImageCopy region{};
        region.imageSubresource = {image.aspect(), 0, 0, 1};
        region.imageExtent = {image.width(), image.height(), 1};
        vkCmdCopyImageToBuffer(cmd, image.handle(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.handle(), 1, &region);
        transition(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, layout, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
                   VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0);
        VkMemoryBarrier2 host{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &host;
        vkCmdPipelineBarrier2(cmd, &dep);
    }, "image-readback"));
    std::vector<uint8_t> out(bytes);
    std::memcpy(out.data(), staging.mapped(), bytes);
    return out;
}

rt::Result<std::vector<float>> download_rgba32f(Context& ctx, const Image& image, VkImageLayout layout,
                                                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access) {
    if (image.format() != VK_FORMAT_R32G32B32A32_SFLOAT)
        return rt::Error{rt::str("image '", image.name(), "' is not RGBA32F")};
    GL_TRY_ASSIGN(auto bytes, download_image(ctx, image, layout, src_stage, src_access));
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

}  // namespace render::vk
