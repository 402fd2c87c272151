#include "render/api/process.h"

#include "runtime/process.h"

namespace render::api {

void apply_process_settings() { rt::tune_process_for_vulkan(); }

}  // namespace render::api
