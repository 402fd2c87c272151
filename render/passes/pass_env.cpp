#include "render/passes/pass_env.h"

#include "render/bvh/gpu_scene.h"
#include "render/gpu/gpu_scene.h"

namespace render::passes {

BufferHandle import_buffer(graph::FrameGraph& g, const std::string& name, const vk::Buffer& b,
                           graph::ResourceState state) {
    graph::ImportedBuffer ib;
    ib.buffer = b.handle();
    ib.size = b.size();
    ib.state = state;
    return g.import_buffer(name, ib);
}

SceneHandles import_scene(graph::FrameGraph& g, const GpuScene& s, const bvh::GpuScene* bvh) {
    SceneHandles h;
    h.frame = import_buffer(g, "frame.constants", s.constants());
    h.positions = import_buffer(g, "scene.positions", s.positions());
    h.normals = import_buffer(g, "scene.normals", s.normals());
    h.uvs = import_buffer(g, "scene.uvs", s.uvs());
    h.triangles = import_buffer(g, "scene.triangles", s.triangles());
    h.meshes = import_buffer(g, "scene.meshes", s.meshes());
    h.instances = import_buffer(g, "scene.instances", s.instances());
    h.materials = import_buffer(g, "scene.materials", s.materials());
    h.textures = import_buffer(g, "scene.textures", s.textures());
    h.texels = import_buffer(g, "scene.texels", s.texels());
    h.lights = import_buffer(g, "scene.lights", s.lights());
    if (bvh) {
        h.bvh = import_buffer(g, "bvh.scene", bvh->buffer());
    }
    return h;
}

}  // namespace render::passes
