// 2D images with one view; readback to the host through a buffer copy.
#pragma once
#include <vulkan/vulkan_core.h>

#include <string>
#include <vector>

#include "render/vk/memory.h"
#include "runtime/error.h"

namespace render::vk {

class Context;

struct ImageDesc {
    VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
    uint32_t width = 0, height = 0;
    VkImageUsageFlags usage = VK_IMAGE_USAGE_STORAGE_BIT;
    std::string name;
};

// Device memory an Image::create(ctx, desc) would hold, asked of the driver without creating the image
// (vkGetDeviceImageMemoryRequirements): for memory budgets before allocation.
rt::Result<VkDeviceSize> image_memory_bytes(Context& ctx, const ImageDesc& desc);

class Image {
public:
    Image() = default;
    static rt::Result<Image> create(Context& ctx, const ImageDesc& desc);
    ~Image() { reset(); }
    Image(Image&& o) noexcept { *this = std::move(o); }
    Image& operator=(Image&& o) noexcept;
    Image(const Image&) = delete;
    Image& operator=(const Image&) = delete;
    void reset();

    VkImage handle() const { return image_; }
    VkImageView view() const { return view_; }
    VkFormat format() const { return format_; }
    uint32_t width() const { return width_; }
    uint32_t height() const { return height_; }
    VkImageAspectFlags aspect() const { return aspect_; }
    const std::string& name() const { return name_; }
    VkDeviceSize memory_bytes() const { return alloc_.size; }   // device memory it holds
    explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

private:
    Context* ctx_ = nullptr;
    VkImage image_ = VK_NULL_HANDLE;
    VkImageView view_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    uint32_t width_ = 0, height_ = 0;
    VkImageAspectFlags aspect_ = VK_IMAGE_ASPECT_COLOR_BIT;
    Allocation alloc_;
    std::string name_;
};

bool is_depth_format(VkFormat f);
uint32_t format_texel_bytes(VkFormat f);  // 0 for formats gridlight does not read back

// Records a layout transition of the whole image with a full barrier between the given stages/accesses.
void transition(VkCommandBuffer cmd, const Image& image, VkImageLayout from, VkImageLayout to,
                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access,
                VkPipelineStageFlags2 dst_stage, VkAccessFlags2 dst_access);

// Copies the image (currently in `layout`, left in it afterwards) to host memory, tightly packed rows.
// Waits for completion; prior GPU writes must be complete or ordered before this submission.
rt::Result<std::vector<uint8_t>> download_image(Context& ctx, const Image& image, VkImageLayout layout,
                                                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access);
// Convenience for RGBA32F images.
rt::Result<std::vector<float>> download_rgba32f(Context& ctx, const Image& image, VkImageLayout layout,
                                                VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access);

}  // namespace render::vk
