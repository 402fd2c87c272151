// The scene on the GPU: geometry, instances, materials, textures and lights from a FrameSnapshot, uploaded
// into storage buffers (scalar layout, shaders/shared/scene_types.h) and updated only when the snapshot says
// they changed. The frame graph imports these buffers; passes read them.
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "render/snapshot/frame_snapshot.h"
#include "render/vk/buffer.h"
#include "runtime/error.h"
#include "shared/frame.h"

namespace render::vk {
class Context;
}

namespace render {

class GpuScene {
public:
    explicit GpuScene(vk::Context& ctx) : ctx_(ctx) {}

    // Brings the buffers up to date with `snap` (uploads only what changed).
    rt::Status update(const FrameSnapshot& snap);

    const vk::Buffer& positions() const { return positions_; }
    const vk::Buffer& normals() const { return normals_; }
    const vk::Buffer& uvs() const { return uvs_; }
    const vk::Buffer& triangles() const { return triangles_; }
    const vk::Buffer& meshes() const { return meshes_; }
    const vk::Buffer& instances() const { return instances_; }
    const vk::Buffer& materials() const { return materials_; }
    const vk::Buffer& textures() const { return textures_; }
    const vk::Buffer& texels() const { return texels_; }
    const vk::Buffer& lights() const { return lights_; }
    const vk::Buffer& constants() const { return constants_; }
    uint32_t instance_count() const { return instance_count_; }
    uint32_t light_count() const { return light_count_; }
    uint32_t total_triangles() const { return total_triangles_; }
    // Triangles of each instance (for draws): first triangle in `triangles`, count.
    struct Draw { uint32_t first_triangle, triangle_count, instance; };
    const std::vector<Draw>& draws() const { return draws_; }

private:
    rt::Status upload_meshes(const FrameSnapshot& snap);
    rt::Status put(vk::Buffer& buf, const void* data, size_t bytes, const char* name);

    vk::Context& ctx_;
    vk::Buffer positions_, normals_, uvs_, triangles_, meshes_, instances_, materials_, textures_, texels_, lights_,
        constants_;
    // What the buffers hold, held (a replaced mesh cannot be freed and its address reused by the new one).
    std::vector<std::shared_ptr<const rt::MeshData>> uploaded_meshes_;
    std::vector<std::shared_ptr<const rt::TextureData>> uploaded_textures_;
    std::vector<shared::GpuMesh> mesh_table_;
    std::vector<Draw> draws_;
    uint32_t instance_count_ = 0, light_count_ = 0, total_triangles_ = 0;
    uint64_t geometry_version_ = ~0ull, light_version_ = ~0ull;
};

}  // namespace render
