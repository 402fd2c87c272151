// A terminal progress line for long CPU work (the path tracer): percentage, rate and time left, redrawn in
// place on a terminal, printed at most every 10 % otherwise (logs stay short).
#pragma once
#include <chrono>
#include <string>

namespace rt {

class ProgressBar {
public:
    // `what` names the work ("path tracing"), `unit` the items counted ("samples").
    ProgressBar(std::string what, std::string unit, double total);
    // Reports `done` items so far (monotonic).
    void update(double done);
    // Ends the line (prints the total time).
    void finish();

private:
    std::string what_, unit_;
    double total_;
    bool tty_;
    int last_decile_ = -1;
    bool finished_ = false;
    std::chrono::steady_clock::time_point start_, last_draw_;
};

}  // namespace rt
