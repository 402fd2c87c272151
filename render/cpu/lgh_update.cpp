#include "render/cpu/lgh_update.h"
#include "render/cpu/lgh_gather.h"

#include <algorithm>
#include <unordered_set>

namespace render::cpu {
namespace {

using glm::ivec3;
using glm::uvec3;
using glm::vec3;

// A valid VPL's level-1 cell and its position inside it.
struct Located {
    uvec3 cell;
    vec3 f;
};

Located locate(const shared::LghHeader& h, const shared::Vpl& v) {
    Located l;
    l.cell = shared::lgh_locate(v.position, h.origin, h.inv_h1, h.level[0].res, l.f);
    return l;
}

// Whether p lies in the root cube (cells 0 .. res - 2 without clamping).
bool inside_root(const shared::LghHeader& h, vec3 p) {
    const vec3 q = (p - h.origin) * h.inv_h1;
    const float top = float(h.level[0].res - 1u);
    return q.x >= 0.0f && q.y >= 0.0f && q.z >= 0.0f && q.x <= top && q.y <= top && q.z <= top;
}

bool is_zero(const shared::LghFixed& f) {
    const shared::LghFixed z = shared::lgh_fixed_zero();
    return f.s0 == z.s0 && f.s1 == z.s1 && f.s2 == z.s2 && f.s3 == z.s3 && f.s4 == z.s4;
}

uint32_t valid_count(std::span<const shared::Vpl> vpls) {
    uint32_t n = 0;
    for (const shared::Vpl& v : vpls) n += shared::lgh_vpl_valid(v.position, v.flux) ? 1u : 0u;
    return n;
}

}  // namespace

rt::Result<CpuLghUpdater> CpuLghUpdater::build(std::span<const shared::Vpl> vpls, float margin,
                                               const CpuLghOptions& options) {
    if (!(margin >= 0.0f && margin <= 16.0f)) return rt::Error{rt::str("lgh update: margin ", margin, " (0 .. 16)")};
    CpuLghUpdater u;
    u.options_ = options;
    u.options_.accumulation = lgh::Accumulation::fixed64;
    u.margin_ = margin;
    GL_TRY(u.rebuild(vpls));
    return u;
}

rt::Status CpuLghUpdater::rebuild(std::span<const shared::Vpl> vpls) {
    if (vpls.size() > 0xffffffffull) return rt::Error{"lgh update: more than 2^32 VPLs"};
    vec3 lo(3.4e38f), hi(-3.4e38f);
    uint32_t valid = 0;
    float max_flux = 0.0f;
    for (const shared::Vpl& v : vpls) {
        if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
        lo = glm::min(lo, v.position);
        hi = glm::max(hi, v.position);
        max_flux = std::max(max_flux, std::max(v.flux.x, std::max(v.flux.y, v.flux.z)));
        ++valid;
    }
    const uint32_t count = uint32_t(vpls.size());
    const uint32_t max_levels =
        options_.max_levels ? std::min(options_.max_levels, shared::k_lgh_max_levels) : shared::lgh_level_count(count);
    // The bounds grown by the margin, exponents with room for twice the VPLs and twice the largest flux (the GPU
    // update's grid too).
    const shared::LghHeader grid =
        shared::lgh_update_header(lo, hi, count, valid, max_flux, max_levels, options_.min_root_size, margin_);
    max_valid_ = shared::lgh_update_max_valid(valid);
    max_flux_ = 2.0f * max_flux;
    GL_TRY_ASSIGN(lgh_, build_lgh_cpu(vpls, options_, &grid));

    cell_vpls_.clear();
    for (const shared::Vpl& v : vpls) {
        if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
        ++cell_vpls_[shared::lgh_cell_key(locate(lgh_.header, v).cell, lgh_.header.level[0].res)];
    }
    sums_.assign(lgh_.header.levels, {});
    for (uint32_t l = 0; l < lgh_.header.levels; ++l) {
        const CpuLghLevel& lv = lgh_.levels[l];
        sums_[l].reserve(lv.keys.size());
        for (size_t i = 0; i < lv.keys.size(); ++i) sums_[l].emplace(lv.keys[i], lv.fixed[i]);
    }
    return {};
}

std::string CpuLghUpdater::grid_refusal(std::span<const shared::Vpl> added, uint32_t valid) const {
    const shared::LghHeader& h = lgh_.header;
    float max_flux = 0.0f;
    for (const shared::Vpl& v : added) {
        if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
        if (!inside_root(h, v.position))
            return rt::str("a VPL at (", v.position.x, ", ", v.position.y, ", ", v.position.z, ") lies outside the root cell");
        max_flux = std::max(max_flux, std::max(v.flux.x, std::max(v.flux.y, v.flux.z)));
    }
    const uint32_t levels = options_.max_levels ? std::min(options_.max_levels, shared::k_lgh_max_levels)
                                                : shared::lgh_level_count(valid);
    if (levels > h.levels || levels + 2 <= h.levels)
        return rt::str(valid, " VPLs call for ", levels, " levels, the grid has ", h.levels);
    if (valid > max_valid_ || max_flux > max_flux_)
        return rt::str("the fixed-point exponents hold ", max_valid_, " VPLs of flux up to ", max_flux_, " (", valid,
                       " VPLs, an added flux of ", max_flux, ")");
    return {};
}

rt::Result<LghUpdateStats> CpuLghUpdater::update(std::span<const shared::Vpl> removed, std::span<const shared::Vpl> added,
                                                 std::span<const shared::Vpl> all) {
    LghUpdateStats st;
    shared::LghHeader& h = lgh_.header;
    st.removed = valid_count(removed);
    st.added = valid_count(added);
    if (st.removed > h.valid_vpls)
        return rt::Error{rt::str("lgh update: ", st.removed, " VPLs removed from a hierarchy of ", h.valid_vpls)};
    const uint32_t valid = h.valid_vpls - st.removed + st.added;
    const uint32_t all_valid = valid_count(all);
    if (all_valid != valid)
        return rt::Error{rt::str("lgh update: the VPL set after the change has ", all_valid, " valid VPLs, the hierarchy's ",
                                 h.valid_vpls, " - ", st.removed, " + ", st.added, " = ", valid)};
    st.reason = grid_refusal(added, valid);
    if (!st.reason.empty()) {
        GL_TRY(rebuild(all));
        st.rebuilt = true;
        return st;
    }
    rt::Status applied = apply_in_place(removed, added, all, valid, st);
    if (!applied) {   // the state is rebuilt from `all`, so the updater stays consistent after the error
        GL_TRY(rebuild(all));
        return std::move(applied).error();
    }
    return st;
}

rt::Status CpuLghUpdater::apply_in_place(std::span<const shared::Vpl> removed, std::span<const shared::Vpl> added,
                                         std::span<const shared::Vpl> all, uint32_t valid, LghUpdateStats& st) {
    shared::LghHeader& h = lgh_.header;
    // Level 1: subtract the removed VPLs' quantized corner contributions, add the added ones'.
    const uint32_t res1 = h.level[0].res;
    std::unordered_set<uint32_t> touched;
    std::vector<std::vector<uint32_t>> touched_by_level(h.levels);
    bool layout_changed = false;   // a vertex was added or dropped at some level
    auto apply = [&](const shared::Vpl& v, bool add) -> rt::Status {
        if (!shared::lgh_vpl_valid(v.position, v.flux)) return {};
        const Located l = locate(h, v);
        const uint32_t key = shared::lgh_cell_key(l.cell, res1);
        if (add) {
            ++cell_vpls_[key];
        } else {
            auto it = cell_vpls_.find(key);
            if (it == cell_vpls_.end())
                return rt::Error{rt::str("lgh update: a removed VPL at (", v.position.x, ", ", v.position.y, ", ",
                                         v.position.z, ") lies in a cell that holds no VPL")};
            if (--it->second == 0) cell_vpls_.erase(it);
        }
        for (uint32_t o = 0; o < 8; ++o) {
            const uvec3 ob(o & 1u, (o >> 1) & 1u, o >> 2);
            shared::LghFixed c = shared::lgh_quantize(
                shared::lgh_contribution(l.f, ob, v.flux, shared::luminance(v.flux), v.normal), h.flux_exp, h.weight_exp);
            if (!add) c = shared::lgh_fixed_negate(c);
            const uint32_t vk = shared::lgh_pack_vertex(l.cell + ob);
            auto [it, fresh] = sums_[0].try_emplace(vk, shared::lgh_fixed_zero());
            layout_changed |= fresh;
            shared::lgh_fixed_add(it->second, c);
            touched.insert(vk);
        }
        return {};
    };
    for (const shared::Vpl& v : removed) GL_TRY(apply(v, false));
    for (const shared::Vpl& v : added) GL_TRY(apply(v, true));
    // A touched vertex stays stored while one of its up to 8 cells holds a VPL; a dropped one must sum to zero.
    for (uint32_t vk : touched) {
        const uvec3 u = shared::lgh_unpack_vertex(vk);
        bool occupied = false;
        for (uint32_t o = 0; o < 8 && !occupied; ++o) {
            const uvec3 ob(o & 1u, (o >> 1) & 1u, o >> 2);
            if (u.x < ob.x || u.y < ob.y || u.z < ob.z) continue;
            const uvec3 c = u - ob;
            if (c.x > res1 - 2 || c.y > res1 - 2 || c.z > res1 - 2) continue;
            occupied = cell_vpls_.count(shared::lgh_cell_key(c, res1)) > 0;
        }
        if (occupied) continue;
        auto it = sums_[0].find(vk);
        if (!is_zero(it->second))
            return rt::Error{"lgh update: a vertex whose cells emptied kept non-zero sums: the removed VPLs were not "
                             "the ones added"};
        sums_[0].erase(it);
        layout_changed = true;
    }
    st.touched.assign(h.levels, 0);
    st.touched[0] = uint32_t(touched.size());
    touched_by_level[0].assign(touched.begin(), touched.end());

    // Upper levels: every coarse vertex V whose support holds a touched fine vertex 2V + k, k in {-1, 0, 1}^3, is
    // gathered again from the level below (stored when one of those fine vertices is).
    for (uint32_t l = 2; l <= h.levels; ++l) {
        const uint32_t fres = h.level[l - 2].res, cres = h.level[l - 1].res;
        const auto& fine = sums_[l - 2];
        auto& coarse = sums_[l - 1];
        std::unordered_set<uint32_t> next;
        for (uint32_t fk : touched) {
            const uvec3 u = shared::lgh_unpack_vertex(fk);
            for (uint32_t z = u.z / 2; z <= (u.z + 1) / 2; ++z)
                for (uint32_t y = u.y / 2; y <= (u.y + 1) / 2; ++y)
                    for (uint32_t x = u.x / 2; x <= (u.x + 1) / 2; ++x)
                        if (x < cres && y < cres && z < cres) next.insert(shared::lgh_pack_vertex(uvec3(x, y, z)));
        }
        for (uint32_t ck : next) {
            shared::LghFixed acc = shared::lgh_fixed_zero();
            const bool stored = gather_coarse(shared::lgh_unpack_vertex(ck), fres, [&](uvec3 u) -> const shared::LghFixed* {
                auto it = fine.find(shared::lgh_pack_vertex(u));
                return it == fine.end() ? nullptr : &it->second;
            }, acc);
            if (stored) layout_changed |= coarse.insert_or_assign(ck, acc).second;
            else layout_changed |= coarse.erase(ck) > 0;
        }
        st.touched[l - 1] = uint32_t(next.size());
        touched_by_level[l - 1].assign(next.begin(), next.end());
        touched = std::move(next);
    }

    h.vpl_count = uint32_t(all.size());
    h.valid_vpls = valid;
    h.invalid_vpls = h.vpl_count - valid;
    h.cells = uint32_t(cell_vpls_.size());
    // Same vertices as before: the touched sums and their grid lights change in place, unless a light appears or
    // disappears (a vertex starts or stops emitting), which shifts the instance buffer like a new vertex does.
    st.layout_kept = !layout_changed && update_touched_in_place(touched_by_level);
    if (st.layout_kept) return {};
    // Otherwise the arrays in storage order, then the ranges, counts and grid lights as a build ends.
    for (uint32_t l = 0; l < h.levels; ++l) {
        CpuLghLevel& lv = lgh_.levels[l];
        lv.keys.clear();
        lv.keys.reserve(sums_[l].size());
        for (const auto& kv : sums_[l]) lv.keys.push_back(kv.first);
        std::sort(lv.keys.begin(), lv.keys.end());   // packed keys sort in bitmap order (z, y, x)
        lv.fixed.resize(lv.keys.size());
        for (size_t i = 0; i < lv.keys.size(); ++i) lv.fixed[i] = sums_[l].at(lv.keys[i]);
    }
    finish_lgh_cpu(lgh_);
    return {};
}

bool CpuLghUpdater::update_touched_in_place(const std::vector<std::vector<uint32_t>>& touched) {
    const shared::LghHeader& h = lgh_.header;
    struct Change {
        uint32_t level, index;   // level - 1 and the vertex's index within it
    };
    std::vector<Change> changes;
    for (uint32_t l = 0; l < h.levels; ++l) {
        const std::vector<uint32_t>& keys = lgh_.levels[l].keys;
        for (uint32_t k : touched[l]) {
            auto it = std::lower_bound(keys.begin(), keys.end(), k);
            if (it == keys.end() || *it != k) return false;   // not stored before: the layout changed after all
            const uint32_t i = uint32_t(it - keys.begin());
            const shared::LghFixed& now = sums_[l].at(k);
            if (shared::lgh_fixed_emit(now) != shared::lgh_fixed_emit(lgh_.levels[l].fixed[i])) return false;
            changes.push_back({l, i});
        }
    }
    for (const Change& c : changes) {
        CpuLghLevel& lv = lgh_.levels[c.level];
        lv.fixed[c.index] = sums_[c.level].at(lv.keys[c.index]);
        if (!shared::lgh_fixed_emit(lv.fixed[c.index])) continue;
        // The level's lights are in storage order: the one of this vertex by its storage index.
        const shared::LghLevel& hl = h.level[c.level];
        const uint32_t vertex = hl.first + c.index;
        auto first = lgh_.lights.begin() + hl.light_first, last = first + hl.light_count;
        auto it = std::lower_bound(first, last, vertex,
                                   [](const shared::GridLight& g, uint32_t v) { return g.vertex < v; });
        *it = shared::lgh_make_light(shared::lgh_dequantize(lv.fixed[c.index], h.flux_exp, h.weight_exp), c.level + 1,
                                     shared::lgh_unpack_vertex(lv.keys[c.index]), hl.spacing, h.origin, vertex);
    }
    return true;
}

}  // namespace render::cpu
