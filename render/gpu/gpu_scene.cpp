#include "render/gpu/gpu_scene.h"

#include <algorithm>
#include <cstring>

#include "render/vk/context.h"

namespace render {

rt::Status GpuScene::put(vk::Buffer& buf, const void* data, size_t bytes, const char* name) {
    const size_t size = std::max<size_t>(bytes, 16);
    if (!buf || buf.size() < size) {
        GL_TRY_ASSIGN(buf, vk::Buffer::create(ctx_, {size, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, vk::MemoryUsage::gpu, name}));
    }
    if (bytes) GL_TRY(vk::upload(ctx_, buf, data, bytes));
    return {};
}

rt::Status GpuScene::upload_meshes(const FrameSnapshot& snap) {
    const std::vector<std::shared_ptr<const rt::MeshData>>& now = snap.meshes;
    const std::vector<std::shared_ptr<const rt::TextureData>>& tex_now = snap.textures;
    // Unchanged meshes and textures keep their buffers; a first frame creates them even for an empty scene.
    if (positions_ && now == uploaded_meshes_ && tex_now == uploaded_textures_) return {};

    std::vector<glm::vec3> pos, nrm;
    std::vector<glm::vec2> uv;
    std::vector<glm::uvec3> tri;
    mesh_table_.clear();
    for (const auto& m : now) {
        shared::GpuMesh gm{};
        gm.first_vertex = static_cast<uint32_t>(pos.size());
        gm.first_triangle = static_cast<uint32_t>(tri.size());
        gm.triangle_count = m ? static_cast<uint32_t>(m->triangles.size()) : 0;
        if (m) {
            const bool has_n = m->normals.size() == m->positions.size();
            const bool has_uv = m->uvs.size() == m->positions.size();
            gm.flags = (has_n ? 1u : 0u) | (has_uv ? 2u : 0u);
            pos.insert(pos.end(), m->positions.begin(), m->positions.end());
            if (has_n) nrm.insert(nrm.end(), m->normals.begin(), m->normals.end());
            else nrm.insert(nrm.end(), m->positions.size(), glm::vec3(0.0f));
            if (has_uv) uv.insert(uv.end(), m->uvs.begin(), m->uvs.end());
            else uv.insert(uv.end(), m->positions.size(), glm::vec2(0.0f));
            tri.insert(tri.end(), m->triangles.begin(), m->triangles.end());
        }
        mesh_table_.push_back(gm);
    }
    GL_TRY(put(positions_, pos.data(), pos.size() * sizeof(glm::vec3), "scene.positions"));
    GL_TRY(put(normals_, nrm.data(), nrm.size() * sizeof(glm::vec3), "scene.normals"));
    GL_TRY(put(uvs_, uv.data(), uv.size() * sizeof(glm::vec2), "scene.uvs"));
    GL_TRY(put(triangles_, tri.data(), tri.size() * sizeof(glm::uvec3), "scene.triangles"));
    GL_TRY(put(meshes_, mesh_table_.data(), mesh_table_.size() * sizeof(shared::GpuMesh), "scene.meshes"));

    std::vector<shared::GpuTexture> tex_table;
    std::vector<glm::vec4> texels;
    for (const auto& t : tex_now) {
        shared::GpuTexture g{};
        g.offset = static_cast<uint32_t>(texels.size());
        g.width = t ? static_cast<uint32_t>(t->width) : 0;
        g.height = t ? static_cast<uint32_t>(t->height) : 0;
        if (t)
            for (size_t i = 0; i + 3 < t->rgba.size(); i += 4)
                texels.emplace_back(t->rgba[i], t->rgba[i + 1], t->rgba[i + 2], t->rgba[i + 3]);
        tex_table.push_back(g);
    }
    GL_TRY(put(textures_, tex_table.data(), tex_table.size() * sizeof(shared::GpuTexture), "scene.textures"));
    GL_TRY(put(texels_, texels.data(), texels.size() * sizeof(glm::vec4), "scene.texels"));
    uploaded_meshes_ = now;
    uploaded_textures_ = tex_now;
    return {};
}

rt::Status GpuScene::update(const FrameSnapshot& snap) {
    if (snap.geometry_version != geometry_version_) {
        GL_TRY(upload_meshes(snap));
        GL_TRY(put(instances_, snap.instances.data(), snap.instances.size() * sizeof(shared::GpuInstance),
                   "scene.instances"));
        GL_TRY(put(materials_, snap.materials.data(), snap.materials.size() * sizeof(shared::GpuMaterial),
                   "scene.materials"));
        instance_count_ = static_cast<uint32_t>(snap.instances.size());
        draws_.clear();
        total_triangles_ = 0;
        for (uint32_t i = 0; i < instance_count_; ++i) {
            const shared::GpuMesh& m = mesh_table_[snap.instances[i].mesh];
            draws_.push_back({m.first_triangle, m.triangle_count, i});
            total_triangles_ += m.triangle_count;
        }
        geometry_version_ = snap.geometry_version;
    }
    if (snap.light_version != light_version_) {
        GL_TRY(put(lights_, snap.lights.data(), snap.lights.size() * sizeof(shared::GpuLight), "scene.lights"));
        light_count_ = static_cast<uint32_t>(snap.lights.size());
        light_version_ = snap.light_version;
    }
    shared::GpuFrame fc{};
    fc.camera = snap.camera;
    fc.frame = static_cast<uint32_t>(snap.frame);
    fc.seed = snap.seed;
    fc.scene_radius = snap.scene_radius;
    fc.ray_epsilon = snap.ray_epsilon;
    fc.light_count = light_count_;
    fc.instance_count = instance_count_;
    fc.width = static_cast<uint32_t>(snap.width);
    fc.height = static_cast<uint32_t>(snap.height);
    GL_TRY(put(constants_, &fc, sizeof(fc), "frame.constants"));
    return {};
}

}  // namespace render
