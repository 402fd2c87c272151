#include "render/api/frame.h"

namespace render::api {

double total_gpu_ms(const FrameOutputs& outputs) {
    double sum = 0.0;
    for (const PassTiming& p : outputs.passes) sum += p.gpu_ms;
    return sum;
}

}  // namespace render::api
