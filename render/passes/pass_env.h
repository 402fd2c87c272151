// What every GPU pass function gets: the device, the pipeline cache, the frame's snapshot, and the scene
// buffers imported into this frame's graph.
#pragma once
#include "render/graph/graph.h"
#include "render/passes/pipeline_cache.h"
#include "render/snapshot/frame_snapshot.h"

namespace render {
class GpuScene;
}
namespace render::bvh {
class GpuScene;
}
namespace render::vk {
class Buffer;
}

namespace render::passes {

using graph::Access;
using graph::BufferHandle;
using graph::ImageHandle;

// Scene buffers as graph resources (imported; written by host uploads before the frame).
struct SceneHandles {
    BufferHandle frame, positions, normals, uvs, triangles, meshes, instances, materials, textures, texels, lights;
    BufferHandle bvh;   // the ray-tracing scene (render/bvh/gpu_scene.h), one buffer
};

struct PassEnv {
    vk::Context& ctx;
    PipelineCache& pipelines;
    const FrameSnapshot& snap;
    const GpuScene& scene;
    const bvh::GpuScene* bvh = nullptr;   // null when the scene has no geometry to trace
    uint32_t bvh_width = 4;
    SceneHandles h;
};

// Imports the whole of buffer `b` into `g` as `name`, in `state` (the state its last frame left it in, if tracked).
BufferHandle import_buffer(graph::FrameGraph& g, const std::string& name, const vk::Buffer& b,
                           graph::ResourceState state = {});

// Imports the scene's buffers into `g`.
SceneHandles import_scene(graph::FrameGraph& g, const GpuScene& scene, const bvh::GpuScene* bvh);

}  // namespace render::passes
