// Checks made before a command renders anything, so that a bad output path fails at once and nothing is
// written (DESIGN.md §10: no partial output): the folder of each output file exists (or, where the command
// creates it, can be created), is a folder and is writable, and the file itself is not a folder.
#pragma once
#include <string>

#include "runtime/error.h"

namespace cli {

// `option` names the command-line option in the message ("--out"). With `create_parent`, a missing folder is
// fine when its nearest existing ancestor is a writable folder (the command creates the rest).
rt::Status check_output_file(const std::string& option, const std::string& path, bool create_parent);

}  // namespace cli
