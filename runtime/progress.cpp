#include "runtime/progress.h"

#include <cstdio>
#include <unistd.h>

namespace rt {

ProgressBar::ProgressBar(std::string what, std::string unit, double total)
    : what_(std::move(what)), unit_(std::move(unit)), total_(total > 0 ? total : 1), tty_(isatty(fileno(stderr)) != 0),
      start_(std::chrono::steady_clock::now()), last_draw_(start_) {}

void ProgressBar::update(double done) {
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double fraction = done / total_;
    const int decile = static_cast<int>(fraction * 10.0);
    if (tty_) {
        if (std::chrono::duration<double>(now - last_draw_).count() < 0.2 && done < total_) return;
    } else if (decile == last_decile_ && done < total_) {
        return;
    }
    last_draw_ = now;
    last_decile_ = decile;
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const double eta = rate > 0 ? (total_ - done) / rate : 0.0;
    const int width = 30, filled = static_cast<int>(fraction * width);
    std::string bar(static_cast<size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "%s%s [%s] %5.1f %%  %.3g %s/s  ETA %.0f s%s", tty_ ? "\r" : "", what_.c_str(), bar.c_str(),
                 fraction * 100.0, rate, unit_.c_str(), eta, tty_ ? "   " : "\n");
    std::fflush(stderr);
}

void ProgressBar::finish() {
    if (finished_) return;
    finished_ = true;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::fprintf(stderr, "%s%s done in %.1f s (%.3g %s/s)\n", tty_ ? "\r" : "", what_.c_str(), elapsed,
                 elapsed > 0 ? total_ / elapsed : 0.0, unit_.c_str());
}

}  // namespace rt
