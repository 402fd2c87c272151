// LGH build parameters and storage sizing (DESIGN.md §7). The level count and spacings themselves are computed
// on the GPU from the VPL count and bounds (shared::lgh_init_header in shaders/shared/lgh.h); the host only
// knows the VPL capacity, hence the most levels a build can have, and sizes every buffer for that.
#pragma once
#include <cstdint>
#include <string>

#include "runtime/error.h"
#include "runtime/settings.h"

namespace render::lgh {

// gather: sort the VPLs by level-1 cell, gather level 1 per vertex, then every upper level from the level
// below (the exact factorisation of the gather from level 1). scatter_all: the baseline, every VPL scattered
// into every level with native atomics (`--set lgh.build=scatter-all`).
enum class BuildMode { gather, scatter_all };
// float32: float raw sums (the default). fixed64: int64 fixed-point raw sums (`--set lgh.deterministic=on`),
// bit-identical across builds, devices, VPL orders and the CPU mirror.
// Why float is the default: the gather build uses no atomics and sums every vertex in a fixed order (sorted
// VPLs, parity classes 0..7, the 27 neighbours in k order), so float builds of the same VPL buffer are already
// bit-identical from frame to frame on one device, which is what temporal filtering and golden tests need;
// fixed point adds independence from the VPL order and from the device (and bit-identity with the CPU
// mirror) at 2x the raw-sum memory (160 vs 80 B a vertex) and 5-20 % more build time on lavapipe (bench
// lgh-build: fixed_over_float_100k, fixed_over_float_1m). The scatter-all baseline with float atomics is not
// deterministic; with lgh.deterministic=on it is (int64 atomics).
enum class Accumulation { float32, fixed64 };

const char* to_string(BuildMode m);
const char* to_string(Accumulation a);

struct LghParams {
    BuildMode mode = BuildMode::gather;
    Accumulation accumulation = Accumulation::float32;
    // H never goes below this (world units), so one VPL or VPLs at one point still give a valid grid.
    float min_root_size = 1e-3f;
    // A level-1 cell holding more VPLs than this is summed in chunks of this many: loop iterations per
    // invocation stay far below llvmpipe's 65,535, and float sums stay short (each chunk's rounding error grows
    // with its length; the chunks are then added).
    uint32_t chunk = 1024;
    friend bool operator==(const LghParams&, const LghParams&) = default;
};

// H's floor for a scene of bounding-sphere radius R: 1e-3 R (and at least 1e-6).
float min_root_size_for_scene(float scene_radius);
// lgh.build, lgh.deterministic from the settings table; min_root_size from the scene radius.
rt::Result<LghParams> params_from_settings(const rt::Settings& settings, float scene_radius);

// Level-1 geometry and the concatenated occupancy bitmap of a hierarchy with `levels` levels (upper bounds for
// every hierarchy with at most that many levels).
struct BitmapLayout {
    uint32_t levels = 1;
    uint32_t cell_words = 0;     // level-1 cells, at word 0
    uint32_t total_words = 0;    // cells + the vertices of levels 1..levels
    uint64_t dense_vertices = 0; // every vertex of every level
};
BitmapLayout bitmap_layout(uint32_t levels);

// What an LghStorage holds.
struct LghCapacity {
    uint32_t vpls = 0;           // VPL slots of the input buffer
    uint32_t max_levels = 1;     // shared::lgh_level_count(vpls)
    uint32_t vertices = 0;       // stored vertices, all levels (grid lights never exceed it)
    Accumulation accumulation = Accumulation::float32;
    friend bool operator==(const LghCapacity&, const LghCapacity&) = default;
};

// A first guess for `vpls` slots: vertices_per_vpl stored vertices per VPL (surfaces need about 1-2 at small
// counts), at most 24 res_1^2 (VPLs on surfaces occupy a number of level-1 cells that grows with res_1^2, so
// 10M VPLs do not reserve 15M vertices), never more than the dense grids. A volume filled with VPLs needs more:
// the build then reports an overflow and the storage grows. LghStorage::fit() replaces the guess by what a
// build needed.
LghCapacity estimate_capacity(uint32_t vpls, Accumulation acc, double vertices_per_vpl = 1.5);

// Bytes of one stored vertex's raw sums (5 x vec4, or 5 x i64vec4).
inline uint64_t sums_bytes_per_vertex(Accumulation a) { return a == Accumulation::fixed64 ? 160 : 80; }

}  // namespace render::lgh
