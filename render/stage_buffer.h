// A host copy of device data as a named frame output (FrameOutputs::buffers): an array, or one value.
#pragma once
#include <cstring>
#include <vector>

#include "render/frame_outputs.h"

namespace render {

template <class T>
StageBuffer stage_buffer_of(const std::vector<T>& v) {
    StageBuffer b;
    b.count = v.size();
    b.bytes.resize(v.size() * sizeof(T));
    if (!v.empty()) std::memcpy(b.bytes.data(), v.data(), b.bytes.size());
    return b;
}

template <class T>
StageBuffer stage_buffer_of_value(const T& value) {
    StageBuffer b;
    b.count = 1;
    b.bytes.resize(sizeof(T));
    std::memcpy(b.bytes.data(), &value, sizeof(T));
    return b;
}

}  // namespace render
