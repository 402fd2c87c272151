#include "runtime/cli/output_paths.h"

#include <filesystem>
#include <unistd.h>

namespace cli {

rt::Status check_output_file(const std::string& option, const std::string& path, bool create_parent) {
    namespace fs = std::filesystem;
    auto fail = [&](const std::string& why) { return rt::Error{rt::str(option, " ", path, ": ", why)}; };
    if (path.empty()) return fail("the path is empty");
    std::error_code ec;
    const fs::path p(path);
    if (fs::is_directory(p, ec)) return fail("is a directory, not a file");
    fs::path parent = p.parent_path();
    if (parent.empty()) parent = ".";
    fs::path existing = parent;
    while (!fs::exists(existing, ec)) {
        if (!create_parent) return fail(rt::str("the directory ", parent.string(), " does not exist"));
        const fs::path up = existing.parent_path();
        if (up == existing) break;  // a root that does not exist
        existing = up.empty() ? fs::path(".") : up;
    }
    if (!fs::is_directory(existing, ec))
        return fail(rt::str(existing.string(), " is not a directory", existing == parent ? "" : " (it cannot hold the output directory)"));
    if (::access(existing.c_str(), W_OK | X_OK) != 0) return fail(rt::str("the directory ", existing.string(), " is not writable"));
    return {};
}

}  // namespace cli
