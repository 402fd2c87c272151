#include "render/nonfinite_scan.h"

#include <cmath>

namespace render {

rt::Status first_non_finite(const std::vector<StageImage>& stages) {
    for (const StageImage& s : stages) {
        if (!s.image) continue;
        size_t bad = 0, first = 0;
        for (size_t i = 0; i < s.image->rgba.size(); ++i)
            if (!std::isfinite(s.image->rgba[i]) && bad++ == 0) first = i / 4;
        if (bad) {
            const size_t w = size_t(std::max(s.image->width, 1));
            return rt::Error{rt::str("debug.nonfinite: stage '", s.name, "' (", s.producer, ") holds ", bad,
                                     " non-finite value(s), the first at pixel (", first % w, ", ", first / w, ")")};
        }
    }
    return {};
}

}  // namespace render
