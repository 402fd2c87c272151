// Keeps the two-level ray-tracing scene (render::bvh::Scene) in step with the frame snapshots: a mesh is
// built when it first appears, refitted when only its vertices changed (same topology, higher revision),
// and the top level is rebuilt when instances move. Both the GPU path (uploads it) and the CPU mirror
// (builds Embree over it) trace this one scene, so they see the same triangles.
#pragma once
#include <memory>
#include <cstdint>
#include <vector>

#include "render/bvh/scene.h"
#include "render/snapshot/frame_snapshot.h"
#include "runtime/error.h"

namespace render {

class SceneGeometry {
public:
    SceneGeometry();
    rt::Status update(const FrameSnapshot& snap);
    const bvh::Scene& scene() const { return scene_; }
    // Triangles dropped as degenerate (zero area), summed over the meshes built so far.
    uint32_t degenerate_dropped() const { return degenerate_dropped_; }

private:
    bvh::Scene scene_;
    // Snapshot mesh index -> the data its BVH was built from (held, so an animation that replaces a mesh cannot
    // free it while it is compared against, nor have its address reused by the new one).
    std::vector<std::shared_ptr<const rt::MeshData>> built_;
    std::vector<uint32_t> bvh_index_;           // snapshot mesh index -> bvh::Scene mesh index
    uint64_t geometry_version_ = ~0ull;
    uint32_t degenerate_dropped_ = 0;
};

}  // namespace render
