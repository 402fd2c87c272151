#include "render/vk/cmd.h"

#include <algorithm>

#include "render/vk/buffer.h"
#include "render/vk/context.h"
#include "render/vk/image.h"
#include "render/vk/pipeline.h"

namespace render::vk {

Bindings& Bindings::buffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset, VkDeviceSize range) {
    Entry e{binding, Kind::buffer};
    e.buffer = {buffer, offset, range};
    entries_.push_back(e);
    return *this;
}

Bindings& Bindings::buffer(uint32_t binding, const Buffer& b) { return buffer(binding, b.handle(), 0, VK_WHOLE_SIZE); }

Bindings& Bindings::storage_image(uint32_t binding, VkImageView view) {
    Entry e{binding, Kind::storage_image};
    e.image = {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
    entries_.push_back(e);
    return *this;
}

Bindings& Bindings::storage_image(uint32_t binding, const Image& image) { return storage_image(binding, image.view()); }

Bindings& Bindings::texture(uint32_t binding, VkImageView view, VkImageLayout layout, VkSampler sampler) {
    Entry e{binding, Kind::texture};
    e.image = {sampler, view, layout};
    entries_.push_back(e);
    return *this;
}

Bindings& Bindings::sampler(uint32_t binding, VkSampler s) {
    Entry e{binding, Kind::sampler};
    e.image = {s, VK_NULL_HANDLE, VK_IMAGE_LAYOUT_UNDEFINED};
    entries_.push_back(e);
    return *this;
}

void Cmd::bind(const Pipeline& p) {
    vkCmdBindPipeline(cmd_, p.bind_point(), p.handle());
    bound_ = &p;
}

void Cmd::bindings(const Bindings& b) {
    GL_VK_ASSERT(bound_, "bindings() without a bound pipeline");
    const Pipeline& p = *bound_;
    std::vector<VkWriteDescriptorSet> writes;
    writes.reserve(p.bindings().size());
    for (const ReflectedBinding& rb : p.bindings()) {
        auto it = std::find_if(b.entries_.begin(), b.entries_.end(),
                               [&](const Bindings::Entry& e) { return e.binding == rb.binding; });
        GL_VK_ASSERT(it != b.entries_.end(), "pipeline ", p.name(), ": binding ", rb.binding, " ('", rb.name,
                     "') was not given");
        VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
        w.dstBinding = rb.binding;
        w.descriptorCount = 1;
        w.descriptorType = rb.type;
        switch (rb.type) {
        case VK_DESCRIPTOR_TYPE_STORAGE_BUFFER:
        case VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER:
            GL_VK_ASSERT(it->kind == Bindings::Kind::buffer, "pipeline ", p.name(), ": binding ", rb.binding, " ('",
                         rb.name, "') needs a buffer");
            w.pBufferInfo = &it->buffer;
            break;
        case VK_DESCRIPTOR_TYPE_STORAGE_IMAGE:
            GL_VK_ASSERT(it->kind == Bindings::Kind::storage_image, "pipeline ", p.name(), ": binding ", rb.binding,
                         " ('", rb.name, "') needs a storage image");
            w.pImageInfo = &it->image;
            break;
        case VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER:
        case VK_DESCRIPTOR_TYPE_SAMPLED_IMAGE:
            GL_VK_ASSERT(it->kind == Bindings::Kind::texture, "pipeline ", p.name(), ": binding ", rb.binding, " ('",
                         rb.name, "') needs a texture");
            GL_VK_ASSERT(rb.type != VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER || it->image.sampler,
                         "pipeline ", p.name(), ": binding ", rb.binding, " ('", rb.name, "') needs a sampler");
            w.pImageInfo = &it->image;
            break;
        case VK_DESCRIPTOR_TYPE_SAMPLER:
            GL_VK_ASSERT(it->kind == Bindings::Kind::sampler, "pipeline ", p.name(), ": binding ", rb.binding, " ('",
                         rb.name, "') needs a sampler");
            w.pImageInfo = &it->image;
            break;
        default: GL_VK_ASSERT(false, "pipeline ", p.name(), ": unsupported descriptor type at binding ", rb.binding);
        }
        writes.push_back(w);
    }
    if (!writes.empty())
        ctx_.cmd_push_descriptor_set(cmd_, p.bind_point(), p.layout(), 0, static_cast<uint32_t>(writes.size()),
                                     writes.data());
}

void Cmd::push_constants(const void* data, uint32_t size) {
    GL_VK_ASSERT(bound_, "push_constants() without a bound pipeline");
    GL_VK_ASSERT(size == bound_->push_constant_size(), "pipeline ", bound_->name(), ": push-constant block is ",
                 bound_->push_constant_size(), " bytes in the shader but ", size, " bytes on the host");
    vkCmdPushConstants(cmd_, bound_->layout(), bound_->push_stages(), 0, size, data);
}

void Cmd::dispatch(uint32_t gx, uint32_t gy, uint32_t gz) {
    if (gx == 0 || gy == 0 || gz == 0) return;
    const uint32_t* max = ctx_.info().limits.maxComputeWorkGroupCount;
    GL_VK_ASSERT(gx <= max[0] && gy <= max[1] && gz <= max[2], "dispatch of ", gx, "x", gy, "x", gz,
                 " workgroups exceeds maxComputeWorkGroupCount");
    vkCmdDispatch(cmd_, gx, gy, gz);
}

void Cmd::dispatch_threads(uint32_t nx, uint32_t ny, uint32_t nz) {
    GL_VK_ASSERT(bound_, "dispatch_threads() without a bound pipeline");
    const uint32_t* ls = bound_->local_size();
    dispatch((nx + ls[0] - 1) / ls[0], (ny + ls[1] - 1) / ls[1], (nz + ls[2] - 1) / ls[2]);
}

void Cmd::dispatch_linear(uint64_t n) {
    GL_VK_ASSERT(bound_, "dispatch_linear() without a bound pipeline");
    if (n == 0) return;
    const uint64_t ls = bound_->local_size()[0];
    const uint64_t groups = (n + ls - 1) / ls;
    const uint64_t max_x = ctx_.info().limits.maxComputeWorkGroupCount[0];
    const uint64_t gx = std::min(groups, max_x);
    const uint64_t gy = (groups + gx - 1) / gx;
    dispatch(static_cast<uint32_t>(gx), static_cast<uint32_t>(gy), 1);
}

void Cmd::begin_rendering(const VkRenderingInfo& info) { vkCmdBeginRendering(cmd_, &info); }
void Cmd::end_rendering() { vkCmdEndRendering(cmd_); }

void Cmd::set_viewport_scissor(int32_t x, int32_t y, uint32_t w, uint32_t h) {
    VkViewport vp{float(x), float(y), float(w), float(h), 0.0f, 1.0f};
    VkRect2D sc{{x, y}, {w, h}};
    vkCmdSetViewport(cmd_, 0, 1, &vp);
    vkCmdSetScissor(cmd_, 0, 1, &sc);
}

void Cmd::draw(uint32_t vertices, uint32_t instances, uint32_t first_vertex, uint32_t first_instance) {
    if (vertices == 0 || instances == 0) return;
    vkCmdDraw(cmd_, vertices, instances, first_vertex, first_instance);
}

void Cmd::draw_indirect(VkBuffer args, VkDeviceSize offset, uint32_t count, uint32_t stride) {
    if (count == 0) return;
    vkCmdDrawIndirect(cmd_, args, offset, count, stride);
}

void Cmd::memory_barrier(VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                         VkAccessFlags2 dst_access) {
    VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd_, &dep);
}

void Cmd::fill_buffer(VkBuffer buffer, uint32_t value, VkDeviceSize offset, VkDeviceSize size) {
    vkCmdFillBuffer(cmd_, buffer, offset, size, value);
}

void Cmd::begin_label(std::string_view name) { ctx_.begin_label(cmd_, name); }
void Cmd::end_label() { ctx_.end_label(cmd_); }

}  // namespace render::vk
