// Fuzz target: glTF import (runtime/scene/gltf_loader.h) through tinygltf into the ECS registry. Inputs that
// start with the GLB magic "glTF" are loaded as .glb, the rest as .gltf JSON. Any input must give a Scene or an
// Error; a Scene must hold only valid meshes (validate_mesh) with in-range handles.
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "ecs/components/material.h"
#include "ecs/components/mesh.h"
#include "runtime/scene/gltf_loader.h"
#include "tests/fuzz/fuzz_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const bool quiet = (fuzz::quiet_logs(), true);
    (void)quiet;
    if (size > (1u << 20)) return -1;
    const bool glb = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string path = fuzz::write_scratch("model", glb ? ".glb" : ".gltf", data, size);
    auto scene = rt::load_gltf(path);
    if (!scene) {
        if (scene.error().message.empty()) std::abort();
        return 0;
    }
    // What the importer promises downstream code: every handle resolves, every mesh passes validation.
    for (auto [e, mesh] : scene->registry.view<ecs::Mesh>().each()) {
        (void)e;
        if (mesh.geometry >= scene->assets.meshes.size()) std::abort();
        if (!rt::validate_mesh(*scene->assets.meshes[mesh.geometry], "fuzz")) std::abort();
    }
    for (auto [e, m] : scene->registry.view<ecs::Material>().each()) {
        (void)e;
        if (m.albedo_texture != ecs::no_handle && m.albedo_texture >= scene->assets.textures.size())
            std::abort();
    }
    return 0;
}
