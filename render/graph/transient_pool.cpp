#include "render/graph/transient_pool.h"

#include <algorithm>
#include <string>

#include "render/vk/context.h"

namespace render::graph {

rt::Result<TransientPool::Entry*> TransientPool::acquire(const ResourceKey& key, uint64_t frame, vk::Context* ctx,
                                                         std::string_view name) {
    Entry* best = nullptr;
    for (auto& e : entries_)
        if (e->key == key && e->last_frame < frame && (!best || e->last_frame > best->last_frame)) best = e.get();
    if (!best) {
        auto e = std::make_unique<Entry>();
        e->id = next_id_++;
        e->key = key;
        if (ctx) {
            const std::string n(name);
            if (key.kind == ResourceKind::buffer) {
                GL_TRY_ASSIGN(e->buffer, vk::Buffer::create(*ctx, {key.size, key.usage, vk::MemoryUsage::gpu, n}));
            } else {
                GL_TRY_ASSIGN(e->image, vk::Image::create(*ctx, {key.format, key.width, key.height, key.usage, n}));
            }
        }
        entries_.push_back(std::move(e));
        best = entries_.back().get();
    } else if (ctx) {  // debug names follow the resources that use the object this frame
        if (best->buffer) ctx->set_name(best->buffer.handle(), name);
        if (best->image) {
            ctx->set_name(best->image.handle(), name);
            ctx->set_name(best->image.view(), name);
        }
    }
    best->last_frame = frame;
    return best;
}

uint64_t TransientPool::memory_bytes() const {
    uint64_t bytes = 0;
    for (const auto& e : entries_) bytes += e->buffer.memory_bytes() + e->image.memory_bytes();
    return bytes;
}

void TransientPool::collect(uint64_t frame) {
    std::erase_if(entries_, [&](const std::unique_ptr<Entry>& e) { return frame > e->last_frame + max_idle_; });
}

}  // namespace render::graph
