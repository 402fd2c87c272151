#include "tests/reliability/stage_diff.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "runtime/error.h"

namespace reliability {
namespace {

void compare_words(const uint8_t* a, const uint8_t* b, size_t bytes, StageDiff& d) {
    d.values = bytes / 4;
    for (size_t i = 0; i < d.values; ++i) {
        uint32_t ua, ub;
        std::memcpy(&ua, a + 4 * i, 4);
        std::memcpy(&ub, b + 4 * i, 4);
        if (ua == ub) continue;
        d.differing++;
        float fa, fb;
        std::memcpy(&fa, &ua, 4);
        std::memcpy(&fb, &ub, 4);
        if (!std::isfinite(fa) || !std::isfinite(fb)) continue;
        const double diff = std::abs(double(fa) - double(fb));
        const double scale = std::max(std::abs(double(fa)), std::abs(double(fb)));
        d.max_abs = std::max(d.max_abs, diff);
        if (scale > 0) d.max_rel = std::max(d.max_rel, diff / scale);
    }
}

}  // namespace

std::string StageDiff::describe() const {
    if (!present) return rt::str(name, ": missing in one of the frames");
    if (!same_size) return rt::str(name, ": sizes differ");
    if (differing == 0) return rt::str(name, ": identical (", values, " values)");
    return rt::str(name, ": ", differing, " of ", values, " values differ, max abs ", max_abs, ", max rel ", max_rel);
}

std::vector<StageDiff> diff_stages(const render::FrameOutputs& a, const render::FrameOutputs& b,
                                   const std::vector<std::string>& names) {
    std::vector<StageDiff> out;
    for (const std::string& name : names) {
        StageDiff d;
        d.name = name;
        const rt::Image* ia = name == "final" ? &a.final : nullptr;
        const rt::Image* ib = name == "final" ? &b.final : nullptr;
        if (!ia) {
            auto fa = a.images.find(name), fb = b.images.find(name);
            if (fa != a.images.end() && fb != b.images.end()) {
                ia = &fa->second;
                ib = &fb->second;
            }
        }
        if (ia && ib) {
            d.present = !ia->rgba.empty() && !ib->rgba.empty();
            d.same_size = ia->width == ib->width && ia->height == ib->height && ia->rgba.size() == ib->rgba.size();
            if (d.present && d.same_size)
                compare_words(reinterpret_cast<const uint8_t*>(ia->rgba.data()),
                              reinterpret_cast<const uint8_t*>(ib->rgba.data()), ia->rgba.size() * 4, d);
        } else {
            auto fa = a.buffers.find(name), fb = b.buffers.find(name);
            if (fa != a.buffers.end() && fb != b.buffers.end()) {
                d.present = true;
                d.same_size = fa->second.bytes.size() == fb->second.bytes.size();
                if (d.same_size) compare_words(fa->second.bytes.data(), fb->second.bytes.data(), fa->second.bytes.size(), d);
            }
        }
        out.push_back(d);
    }
    return out;
}

bool same_records_any_order(const render::StageBuffer& a, const render::StageBuffer& b, size_t record_bytes) {
    if (a.bytes.size() != b.bytes.size() || record_bytes == 0 || a.bytes.size() % record_bytes) return false;
    auto records = [&](const render::StageBuffer& s) {
        std::vector<std::string> r;
        for (size_t o = 0; o < s.bytes.size(); o += record_bytes)
            r.emplace_back(reinterpret_cast<const char*>(s.bytes.data() + o), record_bytes);
        std::sort(r.begin(), r.end());
        return r;
    };
    return records(a) == records(b);
}

}  // namespace reliability
