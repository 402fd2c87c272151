// Physical objects for transient resources, pooled by ResourceKey across frames (Filament's ResourceAllocator):
// a frame's slots take free entries with equal keys, most recently used first; entries unused for more than
// `max_idle_frames` are freed. Without a Vulkan context (null backend) entries hold no objects, only ids.
#pragma once
#include <memory>
#include <string_view>
#include <vector>

#include "render/graph/types.h"
#include "render/vk/buffer.h"
#include "render/vk/image.h"
#include "runtime/error.h"

namespace render::graph {

class TransientPool {
public:
    struct Entry {
        uint32_t id = 0;  // unique for the pool's lifetime
        ResourceKey key;
        uint64_t last_frame = 0;
        vk::Buffer buffer;
        vk::Image image;
    };

    explicit TransientPool(uint32_t max_idle_frames = 3) : max_idle_(max_idle_frames) {}

    // An entry with this key not yet taken in `frame`, created (on ctx, if given) when none is free.
    rt::Result<Entry*> acquire(const ResourceKey& key, uint64_t frame, vk::Context* ctx, std::string_view name);
    // Frees entries whose last use is more than max_idle_frames before `frame`.
    void collect(uint64_t frame);

    size_t size() const { return entries_.size(); }
    uint64_t memory_bytes() const;   // device memory its entries hold
    uint32_t created() const { return next_id_; }

private:
    std::vector<std::unique_ptr<Entry>> entries_;
    uint32_t next_id_ = 0;
    uint32_t max_idle_;
};

}  // namespace render::graph
