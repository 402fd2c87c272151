// Runs the built `gridlight` executable as a child process (no shell: arguments are passed as they are),
// in a given working folder, with stdout and stderr captured separately and a wall-clock limit.
// tests/unit/cli/cli_test.cpp and tests/unit/golden/golden_cli_test.cpp each have a popen() helper of their own;
// this one could move to tests/support and replace both.
#pragma once
#include <string>
#include <vector>

namespace test {

struct ProcessResult {
    int exit_code = -1;   // the exit status, or -1 when the process did not exit normally
    int signal = 0;       // the signal that ended it (a crash), 0 when it exited
    bool timed_out = false;
    std::string out, err;
};

// Runs `argv[0]` (a path) with `argv`, in folder `cwd`, killing it after `timeout_s` seconds.
ProcessResult run_process(const std::vector<std::string>& argv, const std::string& cwd, double timeout_s);

}  // namespace test
