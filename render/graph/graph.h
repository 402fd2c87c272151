// The frame graph (DESIGN.md §5): passes declare what they create, read and write in setup; compile()
// validates, culls, orders, computes lifetimes, derives barriers and assigns pooled physical resources;
// a backend (NullBackend in backend.h, VulkanBackend in vulkan_backend.h) executes the plan. Built anew
// each frame; one backend execute() is one frame for the transient pool.
//
//   const auto& splat = graph.add_pass<Data>("splat",
//       [&](Builder& b, Data& d) { d.hdr = b.write(b.create_image("hdr", {fmt}), Access::color_blend); },
//       [=](PassContext& ctx, const Data& d) { ... ctx.view(d.hdr) ... });
//   graph.export_resource(splat.hdr);
//   GL_TRY(graph.compile());
//
// Misuse during setup (stale handles, wrong access kinds) is recorded and returned by compile(); nothing aborts.
// Cycles: handles come only from earlier declarations, so edges between different passes always point
// forward in declaration order; the only cycle the API can express is a pass reading the version it writes
// itself, which compile() reports like any other cycle (the tests also run the detection on raw graphs
// through compile_stages.h). Frames execute one after another (each submit waits): pooled objects start a
// frame with no pending GPU work; frames in flight would need the pool to carry their last state.
#pragma once
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "render/graph/plan.h"
#include "runtime/error.h"

namespace render::vk {
class Cmd;
}

namespace render::graph {

class PassContext;

namespace detail {

struct DeclaredAccess {
    uint32_t resource;
    Access access;
    bool write;
};

struct VersionNode {
    uint32_t resource = 0;
    int writer = -1;                 // pass that produced this version; -1 for version 0
    std::vector<uint32_t> readers;   // passes that depend on this version's contents
    bool root = false;               // presented, exported, or a write to an imported resource
};

struct ResourceNode {
    std::string name;
    ResourceKind kind = ResourceKind::buffer;
    bool imported = false, exported = false, presented = false;
    BufferInfo buffer;
    ImageInfo image;
    ImportedBuffer imported_buffer;
    ImportedImage imported_image;
    std::vector<uint32_t> versions;  // version number -> VersionNode index
};

struct PassExec {
    virtual ~PassExec() = default;
    virtual void run(PassContext& ctx) const = 0;
};

struct PassNode {
    std::string name;
    bool side_effect = false;
    std::vector<DeclaredAccess> accesses;
    std::vector<uint32_t> reads;   // version nodes whose contents it depends on (a write depends on the previous)
    std::vector<uint32_t> writes;  // version nodes it produces
    std::unique_ptr<PassExec> exec;
};

struct GraphData {
    uint32_t width = 0, height = 0;
    std::vector<ResourceNode> resources;
    std::vector<VersionNode> versions;
    std::vector<PassNode> passes;
    std::vector<std::string> errors;  // setup misuse, reported by compile()

    uint32_t add_resource(ResourceNode node);
    uint32_t add_version(uint32_t resource, int writer);
    // Checks a handle against the current version; records an error naming `who` and returns false if stale.
    bool check_handle(ResourceKind kind, uint32_t index, uint32_t version, const std::string& who);
};

}  // namespace detail

class Builder {
public:
    BufferHandle create_buffer(std::string name, const BufferInfo& info);
    ImageHandle create_image(std::string name, const ImageInfo& info);
    template <ResourceKind K>
    Handle<K> read(Handle<K> h, Access a) { return {h.index, use(K, h.index, h.version, a, false)}; }
    // Returns the next version; the handle passed in becomes stale.
    template <ResourceKind K>
    [[nodiscard]] Handle<K> write(Handle<K> h, Access a) { return {h.index, use(K, h.index, h.version, a, true)}; }
    // Keeps the pass even if nobody reads what it writes (readbacks, counters, debug output).
    void side_effect();

private:
    friend class FrameGraph;
    Builder(detail::GraphData& g, uint32_t pass) : g_(g), pass_(pass) {}
    uint32_t use(ResourceKind kind, uint32_t index, uint32_t version, Access a, bool write);
    detail::GraphData& g_;
    uint32_t pass_;
};

// The physical object behind a resource during execute (null handles for transients on the null backend).
struct PhysicalBinding {
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize size = 0;
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkFormat format = VK_FORMAT_UNDEFINED;
    uint32_t width = 0, height = 0;
    int pool_entry = -1;  // TransientPool entry id of a transient; -1 for imports
};

// What a pass's execute callback sees: resolved resources, the command buffer and the output size.
class PassContext {
public:
    PassContext(const Plan& plan, const PlanPass& pass, const std::vector<PhysicalBinding>& bindings, vk::Cmd* cmd)
        : plan_(plan), pass_(pass), bindings_(bindings), cmd_(cmd) {}
    const std::string& name() const { return pass_.name; }
    VkExtent2D output_size() const { return {plan_.output_width, plan_.output_height}; }
    bool has_gpu() const { return cmd_ != nullptr; }
    vk::Cmd& cmd() const;
    VkCommandBuffer command_buffer() const;

    VkBuffer buffer(BufferHandle h) const { return binding(h.index).buffer; }
    VkDeviceSize size(BufferHandle h) const { return binding(h.index).size; }
    VkImage image(ImageHandle h) const { return binding(h.index).image; }
    VkImageView view(ImageHandle h) const { return binding(h.index).view; }
    VkExtent2D extent(ImageHandle h) const { return {binding(h.index).width, binding(h.index).height}; }
    VkImageLayout layout(ImageHandle h) const;  // the layout the image is in during this pass
    const PhysicalBinding& physical(BufferHandle h) const { return binding(h.index); }
    const PhysicalBinding& physical(ImageHandle h) const { return binding(h.index); }
    // A dynamic-rendering attachment of the image in this pass's layout.
    VkRenderingAttachmentInfo attachment(ImageHandle h, VkAttachmentLoadOp load, VkClearValue clear = {}) const;

private:
    // Asserts (programmer error) that the pass declared the resource.
    const PhysicalBinding& binding(uint32_t resource) const;
    const Plan& plan_;
    const PlanPass& pass_;
    const std::vector<PhysicalBinding>& bindings_;
    vk::Cmd* cmd_;
};

class FrameGraph {
public:
    FrameGraph(uint32_t output_width, uint32_t output_height);
    FrameGraph(const FrameGraph&) = delete;
    FrameGraph& operator=(const FrameGraph&) = delete;

    // setup(Builder&, Data&) runs now; execute(PassContext&, const Data&) runs during a backend's execute.
    template <class Data, class Setup, class Execute>
    const Data& add_pass(std::string name, Setup&& setup, Execute&& execute) {
        struct Impl final : detail::PassExec {
            explicit Impl(Execute&& e) : fn(std::forward<Execute>(e)) {}
            void run(PassContext& ctx) const override { fn(ctx, data); }
            Data data{};
            std::decay_t<Execute> fn;
        };
        auto impl = std::make_unique<Impl>(std::forward<Execute>(execute));
        const uint32_t index = begin_pass(std::move(name));
        Builder builder(data_, index);
        setup(builder, impl->data);
        const Data& data = impl->data;
        data_.passes[index].exec = std::move(impl);
        return data;
    }

    // External or persistent resources: the caller owns them and gives their current state.
    BufferHandle import_buffer(std::string name, const ImportedBuffer& buffer);
    ImageHandle import_image(std::string name, const ImportedImage& image);
    // Keep-alive roots. present() does not transition to PRESENT_SRC yet (no swapchain in the graph).
    // Exported resources stay readable after execute (VulkanBackend::download,
    // final_state()) until the backend's next execute.
    void present(ImageHandle h);
    void export_resource(BufferHandle h) { mark_export(ResourceKind::buffer, h.index, h.version); }
    void export_resource(ImageHandle h) { mark_export(ResourceKind::image, h.index, h.version); }

    // Validates, culls, orders, computes lifetimes, barriers and physical slots; errors name pass and resource.
    rt::Status compile();
    bool compiled() const { return compiled_; }
    uint32_t output_width() const { return data_.width; }
    uint32_t output_height() const { return data_.height; }
    const Plan& plan() const { return plan_; }
    // The state a resource is left in after execute ({} before a successful compile()).
    ResourceState final_state(BufferHandle h) const { return final_state(h.index); }
    ResourceState final_state(ImageHandle h) const { return final_state(h.index); }

    // For backends: runs a pass's execute callback.
    void run_pass(const PlanPass& pass, PassContext& ctx) const { data_.passes[pass.declared].exec->run(ctx); }
    const detail::GraphData& data() const { return data_; }

private:
    uint32_t begin_pass(std::string name);
    ResourceState final_state(uint32_t index) const {
        return index < plan_.resources.size() ? plan_.resources[index].final_state : ResourceState{};
    }
    void mark_export(ResourceKind kind, uint32_t index, uint32_t version);
    detail::GraphData data_;
    Plan plan_;
    bool compiled_ = false;
};

}  // namespace render::graph
