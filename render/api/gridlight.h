// The public API of gridlight in one include: render::api::Renderer (renderer.h), frames and their outputs
// (frame.h), scenes (scene.h), the scene animation systems (systems.h) and the process-wide settings
// (process.h). None of these headers includes Vulkan, Embree, OpenImageIO, nlohmann/json or tinygltf.
#pragma once

#include "render/api/frame.h"
#include "render/api/process.h"
#include "render/api/renderer.h"
#include "render/api/scene.h"
#include "render/api/systems.h"
