// Recording helpers over a VkCommandBuffer: bind a pipeline, push its descriptors (checked against the
// shader's reflected bindings) and push constants (checked against the block size), dispatch and draw.
#pragma once
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <string_view>
#include <vector>

#include "render/vk/check.h"

namespace render::vk {

class Context;
class Pipeline;
class Buffer;
class Image;

// Descriptors for set 0 of one pipeline, written with vkCmdPushDescriptorSetKHR.
class Bindings {
public:
    Bindings& buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
    Bindings& buffer(uint32_t binding, const Buffer& buffer);
    Bindings& storage_image(uint32_t binding, VkImageView view);
    Bindings& storage_image(uint32_t binding, const Image& image);
    // A combined image sampler or a sampled image (whichever the shader declares).
    Bindings& texture(uint32_t binding, VkImageView view, VkImageLayout layout, VkSampler sampler = VK_NULL_HANDLE);
    Bindings& sampler(uint32_t binding, VkSampler sampler);

private:
    friend class Cmd;
    enum class Kind { buffer, storage_image, texture, sampler };
    struct Entry {
        uint32_t binding;
        Kind kind;
        VkDescriptorBufferInfo buffer{};
        VkDescriptorImageInfo image{};
    };
    std::vector<Entry> entries_;
};

class Cmd {
public:
    Cmd(Context& ctx, VkCommandBuffer cmd) : ctx_(ctx), cmd_(cmd) {}
    VkCommandBuffer handle() const { return cmd_; }
    Context& context() const { return ctx_; }

    void bind(const Pipeline& pipeline);
    // Pushes the descriptors for the bound pipeline; every binding the shaders declare must be given.
    void bindings(const Bindings& b);
    void push_constants(const void* data, uint32_t size);
    template <class T>
    void push(const T& value) { push_constants(&value, static_cast<uint32_t>(sizeof(T))); }

    void dispatch(uint32_t gx, uint32_t gy = 1, uint32_t gz = 1);
    // Enough workgroups of the bound pipeline's local size to cover nx*ny*nz threads.
    void dispatch_threads(uint32_t nx, uint32_t ny = 1, uint32_t nz = 1);
    // A 1D range of n threads folded into x*y workgroups so no axis exceeds maxComputeWorkGroupCount;
    // shaders recover the linear index with linear_invocation_index() (shaders/shared/dispatch.glsl).
    void dispatch_linear(uint64_t n);

    void begin_rendering(const VkRenderingInfo& info);
    void end_rendering();
    void set_viewport_scissor(int32_t x, int32_t y, uint32_t w, uint32_t h);
    void draw(uint32_t vertices, uint32_t instances = 1, uint32_t first_vertex = 0, uint32_t first_instance = 0);
    // `count` VkDrawIndirectCommand records at `offset` of `args`, `stride` bytes apart.
    void draw_indirect(VkBuffer args, VkDeviceSize offset, uint32_t count = 1, uint32_t stride = 16);

    // A global memory barrier.
    void memory_barrier(VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                        VkAccessFlags2 dst_access);
    void fill_buffer(VkBuffer buffer, uint32_t value, VkDeviceSize offset = 0, VkDeviceSize size = VK_WHOLE_SIZE);

    void begin_label(std::string_view name);
    void end_label();

private:
    Context& ctx_;
    VkCommandBuffer cmd_;
    const Pipeline* bound_ = nullptr;
};

}  // namespace render::vk
