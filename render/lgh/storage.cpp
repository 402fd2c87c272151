#include "render/lgh/storage.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <utility>

#include "render/passes/pass_env.h"
#include "render/vk/context.h"

namespace render::lgh {
namespace {

constexpr int k_buffers = 7;
constexpr const char* k_names[k_buffers] = {"lgh.header", "lgh.bits", "lgh.ranks", "lgh.keys",
                                            "lgh.sums",   "lgh.lights", "lgh.slots"};

// The buffers of a storage of `capacity` (header, bits, ranks, keys, sums, lights, slots), named with `prefix`.
rt::Result<std::array<vk::BufferDesc, k_buffers>> buffer_descs(LghCapacity capacity, const std::string& prefix) {
    if (capacity.max_levels < 1 || capacity.max_levels > shared::k_lgh_max_levels)
        return rt::Error{rt::str("LGH storage: ", capacity.max_levels, " levels (1..", shared::k_lgh_max_levels, ")")};
    const BitmapLayout b = bitmap_layout(capacity.max_levels);
    const uint64_t v = std::max(capacity.vertices, 1u);
    const uint64_t sums_bytes = v * sums_bytes_per_vertex(capacity.accumulation);
    if (sums_bytes > (uint64_t(1) << 31))
        return rt::Error{rt::str("LGH storage: ", v, " vertices need ", sums_bytes, " bytes of raw sums (over 2 GiB)")};
    const VkDeviceSize sizes[k_buffers] = {sizeof(shared::LghHeader),         (uint64_t(b.total_words) + 1) * 4,
                                           (uint64_t(b.total_words) + 1) * 4, v * 4,
                                           sums_bytes,                        v * sizeof(shared::GridLight),
                                           v * 4};
    std::array<vk::BufferDesc, k_buffers> d;
    for (int i = 0; i < k_buffers; ++i)
        d[i] = {std::max<VkDeviceSize>(sizes[i], 16), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu,
                prefix + k_names[i]};
    // The build's read-only shaders read the header as a uniform buffer (shaders/lgh/common.glsl).
    d[0].usage |= VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT;
    return d;
}

}  // namespace

rt::Result<LghStorage> LghStorage::create(vk::Context& ctx, const LghCapacity& capacity) {
    LghStorage s;
    GL_TRY(s.reserve(ctx, capacity));
    return s;
}

uint64_t LghStorage::memory_bytes() const {
    return header_.memory_bytes() + bits_.memory_bytes() + ranks_.memory_bytes() + keys_.memory_bytes() +
           sums_.memory_bytes() + lights_.memory_bytes() + slots_.memory_bytes();
}

rt::Result<uint64_t> LghStorage::memory_bytes_after(vk::Context& ctx, const LghCapacity& capacity) const {
    if (header_ && capacity == capacity_) return memory_bytes();
    GL_TRY_ASSIGN(const auto descs, buffer_descs(capacity, prefix_));
    uint64_t bytes = 0;
    for (const vk::BufferDesc& d : descs) {
        GL_TRY_ASSIGN(const VkDeviceSize b, vk::buffer_memory_bytes(ctx, d));
        bytes += b;
    }
    return bytes;
}

rt::Status LghStorage::reserve(vk::Context& ctx, const LghCapacity& capacity) {
    if (header_ && capacity == capacity_) return {};
    GL_TRY_ASSIGN(const auto descs, buffer_descs(capacity, prefix_));
    capacity_ = capacity;
    capacity_.vertices = std::max(capacity_.vertices, 1u);
    vk::Buffer* bufs[k_buffers] = {&header_, &bits_, &ranks_, &keys_, &sums_, &lights_, &slots_};
    for (int i = 0; i < k_buffers; ++i) {
        GL_TRY_ASSIGN(*bufs[i], vk::Buffer::create(ctx, descs[i]));
    }
    // A header with no levels until the first build, so an import before it reads as empty.
    shared::LghHeader h{};
    GL_TRY(vk::upload(ctx, header_, &h, sizeof(h)));
    for (auto& st : states_) st = {};
    built_ = false;
    by_slot_ = false;
    return {};
}

uint64_t lgh_storage_bytes(const LghCapacity& capacity) {
    const BitmapLayout b = bitmap_layout(capacity.max_levels);
    const uint64_t v = std::max(capacity.vertices, 1u);
    auto sz = [](uint64_t x) { return std::max<uint64_t>(x, 16); };
    return sz(sizeof(shared::LghHeader)) + 2 * sz((uint64_t(b.total_words) + 1) * 4) + sz(v * 4) +
           sz(v * sums_bytes_per_vertex(capacity.accumulation)) + sz(v * sizeof(shared::GridLight)) + sz(v * 4);
}

uint64_t LghStorage::bytes() const {
    return header_.size() + bits_.size() + ranks_.size() + keys_.size() + sums_.size() + lights_.size() +
           slots_.size();
}

LghHandles LghStorage::import_into(graph::FrameGraph& graph) {
    const vk::Buffer* bufs[k_buffers] = {&header_, &bits_, &ranks_, &keys_, &sums_, &lights_, &slots_};
    for (int i = 0; i < k_buffers; ++i) {
        handles_[i] = passes::import_buffer(graph, prefix_ + k_names[i], *bufs[i], states_[i]);
    }
    LghHandles h;
    h.header = handles_[0];
    h.bits = handles_[1];
    h.ranks = handles_[2];
    h.keys = handles_[3];
    h.sums = handles_[4];
    h.lights = handles_[5];
    h.slots = handles_[6];
    h.light_capacity = capacity_.vertices;
    return h;
}

void LghStorage::end_frame(const graph::FrameGraph& graph, bool rebuilt) {
    for (int i = 0; i < k_buffers; ++i) {
        const graph::ResourceState s = graph.final_state(handles_[i]);
        if (s.stage != 0) states_[i] = s;
    }
    if (rebuilt) {
        built_ = true;
        by_slot_ = false;
    }
}

void LghStorage::swap_slots(vk::Buffer& other, graph::ResourceState& other_state) {
    std::swap(slots_, other);
    std::swap(states_[6], other_state);
    by_slot_ = true;
}

rt::Result<shared::LghHeader> LghStorage::read_header(vk::Context& ctx) const {
    shared::LghHeader h{};
    GL_TRY(vk::download(ctx, header_, &h, sizeof(h)));
    return h;
}

rt::Result<std::vector<uint32_t>> LghStorage::read_slots(vk::Context& ctx, const shared::LghHeader& h) const {
    const uint32_t n = std::min(h.vertices, capacity_.vertices);
    if (!by_slot_) {
        std::vector<uint32_t> identity(n);
        for (uint32_t i = 0; i < n; ++i) identity[i] = i;
        return identity;
    }
    return vk::download_vector<uint32_t>(ctx, slots_, n);
}

rt::Result<std::vector<shared::GridLight>> LghStorage::read_instance_lights(vk::Context& ctx,
                                                                           const shared::LghHeader& h) const {
    return vk::download_vector<shared::GridLight>(ctx, lights_, std::min(h.lights, capacity_.vertices));
}

rt::Result<std::vector<shared::GridLight>> LghStorage::read_lights(vk::Context& ctx, const shared::LghHeader& h) const {
    GL_TRY_ASSIGN(std::vector<shared::GridLight> raw, read_instance_lights(ctx, h));
    if (!by_slot_) return raw;
    GL_TRY_ASSIGN(const std::vector<uint32_t> slots, read_slots(ctx, h));
    // Vertex i's light is at its slot; in storage order (level by level) the emitting ones are what a build compacts.
    std::vector<shared::GridLight> out;
    for (uint32_t i = 0; i < slots.size(); ++i) {
        if (slots[i] >= raw.size())
            return rt::Error{rt::str("LGH storage: vertex ", i, " has slot ", slots[i], " of ", raw.size(), " lights")};
        shared::GridLight g = raw[slots[i]];
        if (!shared::lgh_light_emits(g)) continue;
        g.vertex = i;
        out.push_back(g);
    }
    return out;
}

shared::LghHeader LghStorage::build_light_ranges(shared::LghHeader h, const std::vector<shared::GridLight>& lights) const {
    if (!by_slot_) return h;
    uint32_t at = 0;
    for (uint32_t l = 1; l <= shared::k_lgh_max_levels; ++l) {
        shared::LghLevel& lv = h.level[l - 1];
        lv.light_first = at;
        while (at < lights.size() && lights[at].level == l) ++at;
        lv.light_count = l <= h.levels ? at - lv.light_first : 0;
        if (l > h.levels) lv.light_first = 0;
    }
    h.lights = uint32_t(lights.size());
    return h;
}

rt::Result<std::vector<uint32_t>> LghStorage::read_keys(vk::Context& ctx, const shared::LghHeader& h) const {
    return vk::download_vector<uint32_t>(ctx, keys_, std::min(h.vertices, capacity_.vertices));
}

namespace {
// The raw sums of the stored vertices in storage order: at index i after a build, at slots[i] after an update.
template <class T>
rt::Result<std::vector<T>> read_vertex_sums(vk::Context& ctx, const LghStorage& s, const shared::LghHeader& h) {
    const size_t n = std::min(h.vertices, s.capacity().vertices);
    if (!s.by_slot()) return vk::download_vector<T>(ctx, s.sums(), n);
    GL_TRY_ASSIGN(const std::vector<uint32_t> slots, s.read_slots(ctx, h));
    GL_TRY_ASSIGN(const std::vector<T> all, vk::download_vector<T>(ctx, s.sums(), s.capacity().vertices));
    std::vector<T> out(n);
    for (size_t i = 0; i < n; ++i) {
        if (slots[i] >= all.size()) return rt::Error{rt::str("LGH storage: vertex ", i, " has slot ", slots[i])};
        out[i] = all[slots[i]];
    }
    return out;
}
}  // namespace

rt::Result<std::vector<shared::LghSums>> LghStorage::read_sums(vk::Context& ctx, const shared::LghHeader& h) const {
    if (capacity_.accumulation != Accumulation::float32)
        return rt::Error{"LGH storage: read_sums() of a fixed-point hierarchy (use read_fixed)"};
    return read_vertex_sums<shared::LghSums>(ctx, *this, h);
}

rt::Result<std::vector<shared::LghFixed>> LghStorage::read_fixed(vk::Context& ctx, const shared::LghHeader& h) const {
    if (capacity_.accumulation != Accumulation::fixed64)
        return rt::Error{"LGH storage: read_fixed() of a float hierarchy (use read_sums)"};
    return read_vertex_sums<shared::LghFixed>(ctx, *this, h);
}

rt::Result<bool> LghStorage::fit(vk::Context& ctx, const shared::LghHeader& h) {
    if ((h.overflow & 2u) != 0)
        return rt::Error{rt::str("LGH build: the heavy-cell queue overflowed (a bug: it is sized for the worst case): ",
                                 h.heavy_vertices, " heavy cells in ", h.heavy_chunks, " chunks, ", h.cells, " cells, ",
                                 h.valid_vpls, " valid VPLs, ", h.levels, " levels")};
    const uint32_t need = std::max(h.required_vertices, 1u);
    const double dense = double(layout().dense_vertices);
    // Grow on overflow; shrink when under 40 % is used; either way to what the build needed + 10 %.
    if (h.overflow == 0 && double(need) >= 0.4 * double(capacity_.vertices)) return false;
    LghCapacity c = capacity_;
    c.vertices = uint32_t(std::min(std::ceil(double(need) * 1.1) + 1024.0, dense));
    if (c.vertices == capacity_.vertices) return false;
    GL_TRY(reserve(ctx, c));
    return true;
}

}  // namespace render::lgh
