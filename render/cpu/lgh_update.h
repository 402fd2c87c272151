// Dynamic update of the LGH instead of a rebuild (issue D1), CPU side: the fixed-point hierarchy of the CPU mirror
// (render/cpu/lgh_build.h) updated in place when some VPLs are removed and others added (a VPL that moves or
// changes its flux is one of each). Raw sums are int64 fixed point, so subtracting a removed VPL's quantized
// contributions from the level-1 vertices of its cell and adding the new ones is exact: after any sequence of
// updates the hierarchy is bit-identical to a fresh build of the same VPLs on the same grid (root cell, level
// count and exponents). Only the touched level-1 vertices change; the upper-level vertices whose support holds a
// touched vertex of the level below are gathered again (the build's formula), the others are kept. Vertices whose
// cells all emptied are dropped, newly occupied cells add theirs.
//
// The grid is kept across updates: its root cube holds the first build's bounds grown by `margin` (a fraction
// of their largest extent) and its exponents leave room for twice the first build's VPL count and largest flux,
// so small motions and moderate growth never force a rebuild. An update rebuilds (on a new grid, reported in
// LghUpdateStats::rebuilt and ::reason) when an added VPL lies outside the root cube, when the VPL count calls
// for another level count than the grid's (more levels, or two fewer), or when the count or flux would overflow
// the exponents.
#pragma once
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/cpu/lgh_build.h"

namespace render::cpu {

struct LghUpdateStats {
    bool rebuilt = false;
    std::string reason;                 // why it rebuilt ("" when updated in place)
    uint32_t removed = 0, added = 0;    // valid VPLs subtracted and added
    std::vector<uint32_t> touched;      // per level (index l - 1): vertices gathered again (level 1: updated)
    bool layout_kept = false;           // no vertex added, dropped or starting/stopping to emit: arrays written in place
};

class CpuLghUpdater {
public:
    // The fixed-point hierarchy of `vpls` on an update-friendly grid (see above).
    static rt::Result<CpuLghUpdater> build(std::span<const shared::Vpl> vpls, float margin = 0.25f,
                                           const CpuLghOptions& options = {});

    // Subtracts `removed` (VPLs of the current set, as they were added) and adds `added`; `all` is the VPL set after
    // the change, for a rebuild when the grid cannot hold it. A removed VPL that is not in the hierarchy is an error
    // (the hierarchy is then rebuilt from `all`, so it stays usable).
    rt::Result<LghUpdateStats> update(std::span<const shared::Vpl> removed, std::span<const shared::Vpl> added,
                                      std::span<const shared::Vpl> all);

    const CpuLgh& lgh() const { return lgh_; }
    float margin() const { return margin_; }

private:
    rt::Status rebuild(std::span<const shared::Vpl> vpls);
    rt::Status apply_in_place(std::span<const shared::Vpl> removed, std::span<const shared::Vpl> added,
                              std::span<const shared::Vpl> all, uint32_t valid, LghUpdateStats& st);
    // When no vertex was added or dropped: writes the touched vertices' sums (keys of each level, index l - 1) and
    // their grid lights in place; false (nothing written) when a vertex starts or stops emitting.
    bool update_touched_in_place(const std::vector<std::vector<uint32_t>>& touched);
    // Why the grid cannot take `added` on top of `valid` VPLs ("" when it can).
    std::string grid_refusal(std::span<const shared::Vpl> added, uint32_t valid) const;

    CpuLghOptions options_;
    float margin_ = 0.25f;
    uint32_t max_valid_ = 0;   // the exponents hold sums of this many VPLs of flux up to max_flux_
    float max_flux_ = 0.0f;
    CpuLgh lgh_;
    std::unordered_map<uint32_t, uint32_t> cell_vpls_;                  // level-1 cell key -> its valid VPLs
    std::vector<std::unordered_map<uint64_t, shared::LghFixed>> sums_;  // per level: linear vertex index -> sums
};

}  // namespace render::cpu
