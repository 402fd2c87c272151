// The NaN/Inf policy's debug check (`--set debug.nonfinite=on`): the stage outputs of a frame, in the order the
// passes (or the CPU mirror's stages) produced them, scanned for non-finite values; the first stage that holds one
// is named with its producer and the first such pixel.
#pragma once
#include <string>
#include <vector>

#include "runtime/error.h"
#include "runtime/image.h"

namespace render {

struct StageImage {
    std::string name;       // the stage output ("indirect", "gbuffer.normal", ...)
    std::string producer;   // the pass (GPU) or stage (CPU) that wrote it
    const rt::Image* image = nullptr;
};

rt::Status first_non_finite(const std::vector<StageImage>& stages_in_order);

}  // namespace render
