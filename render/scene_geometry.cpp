#include "render/scene_geometry.h"

#include "runtime/log.h"

namespace render {

SceneGeometry::SceneGeometry() : scene_(bvh::SceneOptions{}) {}

rt::Status SceneGeometry::update(const FrameSnapshot& snap) {
    if (snap.geometry_version == geometry_version_) return {};
    built_.resize(snap.meshes.size(), nullptr);
    bvh_index_.resize(snap.meshes.size(), ~0u);
    // Meshes used by an instance this frame.
    std::vector<bool> used(snap.meshes.size(), false);
    for (const auto& inst : snap.instances) used[inst.mesh] = true;
    for (size_t i = 0; i < snap.meshes.size(); ++i) {
        const std::shared_ptr<const rt::MeshData>& m = snap.meshes[i];
        if (!used[i] || !m || built_[i] == m) continue;
        const bool same_topology = built_[i] && bvh_index_[i] != ~0u && built_[i]->triangles == m->triangles &&
                                   built_[i]->positions.size() == m->positions.size();
        if (same_topology) {
            GL_TRY(scene_.refit_mesh(bvh_index_[i], m->positions));
        } else {
            bvh::TriangleMesh tm;
            tm.name = m->name.empty() ? rt::str("mesh ", i) : m->name;
            tm.positions = m->positions;
            tm.indices = m->triangles;
            bvh::MeshStats stats;
            GL_TRY_ASSIGN(bvh_index_[i], scene_.add_mesh(std::move(tm), &stats));
            if (stats.degenerate_dropped) {
                degenerate_dropped_ += stats.degenerate_dropped;
                rt::log_warn("mesh '", m->name, "': ", stats.degenerate_dropped, " zero-area triangle(s) dropped");
            }
        }
        built_[i] = m;   // shares ownership
    }
    std::vector<bvh::Instance> instances;
    instances.reserve(snap.instances.size());
    for (size_t i = 0; i < snap.instances.size(); ++i) {
        bvh::Instance bi;
        bi.mesh = bvh_index_[snap.instances[i].mesh];
        bi.transform = bvh::Transform3x4::from_mat4(snap.instances[i].world);
        bi.id = static_cast<uint32_t>(i);
        instances.push_back(bi);
    }
    GL_TRY(scene_.set_instances(std::move(instances)));
    geometry_version_ = snap.geometry_version;
    return {};
}

}  // namespace render
