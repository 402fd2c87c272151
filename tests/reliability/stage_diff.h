// Bit-for-bit comparison of two frames' outputs, stage by stage in the order the passes write them, with the
// size of any difference (how many values differ, the largest absolute and relative difference) so that the
// first stage that differs and the size of the difference can be named.
#pragma once
#include <string>
#include <vector>

#include "render/frame_outputs.h"

namespace reliability {

struct StageDiff {
    std::string name;
    bool present = false;        // both frames have it
    size_t values = 0;           // 32-bit values compared
    size_t differing = 0;        // values whose bits differ
    double max_abs = 0.0;        // as floats (finite pairs)
    double max_rel = 0.0;        // |a - b| / max(|a|, |b|)
    bool same_size = true;
    bool identical() const { return present && same_size && differing == 0; }
    std::string describe() const;
};

// The stages of `names` ("final" is the final image; buffers and images by their export names).
std::vector<StageDiff> diff_stages(const render::FrameOutputs& a, const render::FrameOutputs& b,
                                   const std::vector<std::string>& names);

// For a buffer of fixed-size records (e.g. "vpls"): the two hold the same records, in any order.
bool same_records_any_order(const render::StageBuffer& a, const render::StageBuffer& b, size_t record_bytes);

}  // namespace reliability
