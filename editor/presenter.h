// The editor's window on screen: a Vulkan surface and swapchain for a GLFW window, one render pass for
// Dear ImGui (its 1.86 Vulkan backend needs a VkRenderPass), and per frame: the rendered stage image copied
// into the viewport rectangle of the swapchain image, the ImGui draw data over it, an optional readback of
// the whole composed image (screenshots), present. One frame in flight: the editor's frame graph renders
// synchronously on the same queue, so more would buy nothing.
#pragma once
#include <vulkan/vulkan_core.h>

#include <cstdint>
#include <memory>
#include <vector>

#include "render/vk/buffer.h"
#include "runtime/error.h"
#include "runtime/image.h"

struct GLFWwindow;
struct ImDrawData;

namespace render::vk {
class Context;
}

namespace editor {

// Pixels to show in the viewport rectangle: BGRA8, `width` x `height`, top row first.
struct ViewportPixels {
    int x = 0, y = 0;            // top-left corner in the window, pixels
    int width = 0, height = 0;
    const uint8_t* bgra = nullptr;
};

class Presenter {
public:
    // Creates the surface, swapchain, render pass and the ImGui Vulkan backend (ImGui's context must exist).
    static rt::Result<std::unique_ptr<Presenter>> create(render::vk::Context& ctx, GLFWwindow* window);
    ~Presenter();
    Presenter(const Presenter&) = delete;
    Presenter& operator=(const Presenter&) = delete;

    // Draws one frame: clear, copy `viewport` (may be null), ImGui on top, present. With `readback` non-null
    // the composed image is also read back into it (linear [0,1] display values, RGBA).
    rt::Status draw(const ViewportPixels* viewport, ImDrawData* ui, rt::Image* readback);

    VkExtent2D extent() const { return extent_; }

private:
    explicit Presenter(render::vk::Context& ctx) : ctx_(ctx) {}
    rt::Status init(GLFWwindow* window);
    rt::Status init_imgui();

    render::vk::Context& ctx_;
    VkSurfaceKHR surface_ = VK_NULL_HANDLE;
    VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    std::vector<VkImage> images_;
    std::vector<VkImageView> views_;
    std::vector<VkFramebuffer> framebuffers_;
    std::vector<VkSemaphore> render_done_;   // one per swapchain image (signalled by the frame, waited by present)
    VkRenderPass render_pass_ = VK_NULL_HANDLE;
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkSemaphore acquired_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    VkDescriptorPool imgui_pool_ = VK_NULL_HANDLE;
    bool imgui_ready_ = false;
    render::vk::Buffer staging_;    // viewport pixels
    render::vk::Buffer readback_;   // screenshots
};

}  // namespace editor
