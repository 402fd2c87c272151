#include "runtime/cli/frame_figures.h"

#include <cstring>

namespace cli {

double pass_ms(const render::FrameOutputs& o, const std::string& name) {
    double t = 0;
    for (const auto& p : o.passes)
        if (p.name == name) t += p.gpu_ms;
    return t;
}

double frame_ms(const render::FrameOutputs& o) {
    double t = 0;
    for (const auto& p : o.passes) t += p.gpu_ms;
    return t;
}

rt::Image every_nth_pixel(const rt::Image& im, int stride) {
    rt::Image out((im.width + stride - 1) / stride, (im.height + stride - 1) / stride);
    for (int y = 0; y < out.height; ++y)
        for (int x = 0; x < out.width; ++x)
            std::memcpy(out.pixel(x, y), im.pixel(x * stride, y * stride), 4 * sizeof(float));
    return out;
}

}  // namespace cli
