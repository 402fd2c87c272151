#include "render/passes/heightfield.h"

#include <cstring>

#include "render/passes/heightfield_params.h"
#include "render/vk/buffer.h"
#include "render/vk/cmd.h"
#include "render/vk/context.h"

namespace render::passes {
namespace {

// What a terrain's SH buffers were built from: anything else changing forces a rebuild.
struct Key {
    const rt::HeightFieldData* heights = nullptr;
    uint32_t revision = 0;
    uint64_t version = 0;
    std::vector<uint8_t> lights;
    std::array<glm::vec3, 16> env{};
    uint32_t azimuths = 0, samples_per_level = 0, subsample = 0, bounces = 0, key_azimuths = 0;
    float key_delta = 0.0f;
    shared::GpuMaterial material{};
    const rt::TextureData* texture = nullptr;
    float cell = 0.0f, height_scale = 0.0f;
    glm::mat4 frame{1.0f};
    uint32_t width = 0, depth = 0;

    bool operator==(const Key& o) const {
        return heights == o.heights && revision == o.revision && version == o.version && lights == o.lights &&
               env == o.env && azimuths == o.azimuths && samples_per_level == o.samples_per_level &&
               subsample == o.subsample && bounces == o.bounces && key_azimuths == o.key_azimuths && key_delta == o.key_delta &&
               std::memcmp(&material, &o.material, sizeof(material)) == 0 && texture == o.texture &&
               cell == o.cell && height_scale == o.height_scale && frame == o.frame && width == o.width &&
               depth == o.depth;
    }
};

Key make_key(const FrameSnapshot& snap, const TerrainSnapshot& t) {
    Key k;
    k.heights = t.heights.get();
    k.revision = t.heights_revision;
    k.version = t.version;
    k.lights.resize(snap.lights.size() * sizeof(shared::GpuLight));
    if (!snap.lights.empty()) std::memcpy(k.lights.data(), snap.lights.data(), k.lights.size());
    k.env = t.environment_sh;
    k.azimuths = t.gi.azimuths;
    k.samples_per_level = t.gi.samples_per_level;
    k.subsample = t.gi.subsample;
    k.bounces = t.gi.bounces;
    k.key_azimuths = t.gi.key_azimuths;
    k.key_delta = t.gi.key_delta;
    if (t.material < snap.materials.size()) k.material = snap.materials[t.material];
    if (k.material.texture != shared::k_no_texture && k.material.texture < snap.textures.size())
        k.texture = snap.textures[k.material.texture].get();
    k.cell = t.cell;
    k.height_scale = t.height_scale;
    k.frame = t.frame;
    k.width = uint32_t(t.width);
    k.depth = uint32_t(t.depth);
    return k;
}

// Persistent buffers are imported with a conservative previous state: the last frame's compute writes or a
// staging copy (frames run one after another, so this orders every earlier access before this frame's).
graph::ImportedBuffer persistent(const vk::Buffer& b) {
    graph::ImportedBuffer ib;
    ib.buffer = b.handle();
    ib.size = b.size();
    ib.state.stage = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_TRANSFER_BIT;
    ib.state.access = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT;
    return ib;
}

constexpr VkPipelineStageFlags2 k_cs = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
constexpr VkAccessFlags2 k_rw = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;

}  // namespace

struct HeightfieldCache::Impl {
    struct Terrain {
        vk::Buffer constants, staging, heights, radiance, sky, ind_total, ind_a, ind_b, key_sh;
        shared::HfParams params{};
        Key key;
        bool built = false;
        bool rebuilt = false;
    };
    std::vector<std::unique_ptr<Terrain>> terrains;

    static rt::Status ensure(vk::Context& ctx, vk::Buffer& b, size_t bytes, vk::MemoryUsage mem, const std::string& name) {
        bytes = std::max<size_t>(bytes, 16);
        if (b && b.size() >= bytes) return {};
        GL_TRY_ASSIGN(b, vk::Buffer::create(ctx, {bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, mem, name}));
        return {};
    }
};

HeightfieldCache::HeightfieldCache() : impl_(std::make_unique<Impl>()) {}
HeightfieldCache::~HeightfieldCache() = default;

size_t HeightfieldCache::bytes() const {
    size_t n = 0;
    for (const auto& t : impl_->terrains)
        for (const vk::Buffer* b : {&t->constants, &t->staging, &t->heights, &t->radiance, &t->sky, &t->ind_total,
                                    &t->ind_a, &t->ind_b, &t->key_sh})
            if (*b) n += b->size();
    return n;
}

bool HeightfieldCache::rebuilt(size_t index) const {
    return index < impl_->terrains.size() && impl_->terrains[index]->rebuilt;
}

HeightfieldCache::Buffers HeightfieldCache::buffers(size_t index) const {
    Buffers b;
    if (index >= impl_->terrains.size()) return b;
    const Impl::Terrain& t = *impl_->terrains[index];
    b.heights = t.heights.handle();
    b.radiance = t.radiance.handle();
    b.sky = t.sky.handle();
    b.indirect = t.ind_total.handle();
    b.heights_count = heightfield_pyramid_entries(t.params);
    b.radiance_count = b.heights_count * 4;
    b.sky_count = heightfield_receivers(t.params) * 27;
    b.indirect_count = heightfield_receivers(t.params) * 27;
    return b;
}

rt::Result<std::vector<float>> HeightfieldCache::download(vk::Context& ctx, size_t index, const std::string& which) const {
    if (index >= impl_->terrains.size()) return rt::Error{rt::str("heightfield: no terrain ", index)};
    const Impl::Terrain& t = *impl_->terrains[index];
    const Buffers b = buffers(index);
    if (which == "heights") return vk::download_vector<float>(ctx, t.heights, b.heights_count);
    if (which == "radiance") return vk::download_vector<float>(ctx, t.radiance, b.radiance_count);
    if (which == "sky") return vk::download_vector<float>(ctx, t.sky, b.sky_count);
    if (which == "indirect") return vk::download_vector<float>(ctx, t.ind_total, b.indirect_count);
    return rt::Error{rt::str("heightfield: unknown buffer '", which, "' (heights, radiance, sky, indirect)")};
}

namespace {

struct TerrainPasses {
    BufferHandle params, heights, vis, indirect, key;
};

// The rebuild passes of one terrain (its key changed).
rt::Result<TerrainPasses> add_rebuild(graph::FrameGraph& g, PassEnv& env, HeightfieldCache::Impl::Terrain& st,
                                      const TerrainSnapshot& t, std::shared_ptr<const Key> key, BufferHandle params,
                                      const std::string& tag) {
    const shared::HfParams& P = st.params;
    auto pipe = [&](const std::string& shader, uint32_t spec) -> rt::Result<const vk::Pipeline*> {
        vk::ComputePipelineDesc d{shader};
        d.spec.set(0, spec);
        return env.pipelines.compute(rt::str(shader, ":", spec), d);
    };
    GL_TRY_ASSIGN(const vk::Pipeline* pyramid1, pipe("heightfield/pyramid.comp", 1));
    GL_TRY_ASSIGN(const vk::Pipeline* pyramid4, pipe("heightfield/pyramid.comp", 4));
    const bool with_key = P.key_azimuths > 0;
    GL_TRY_ASSIGN(const vk::Pipeline* visibility, pipe("heightfield/visibility.comp", with_key ? 1u : 0u));

    // Level 0 of the heights, in metres, through the staging buffer.
    const size_t n0 = size_t(P.width) * P.depth;
    float* dst = static_cast<float*>(st.staging.mapped());
    if (!dst) return rt::Error{"heightfield: the staging buffer is not host-visible"};
    for (size_t i = 0; i < n0; ++i) dst[i] = t.heights->heights[i] * t.height_scale;

    BufferHandle staging = g.import_buffer("heightfield.staging" + tag, [&] {
        graph::ImportedBuffer ib;
        ib.buffer = st.staging.handle();
        ib.size = st.staging.size();
        ib.state.stage = VK_PIPELINE_STAGE_2_HOST_BIT;
        ib.state.access = VK_ACCESS_2_HOST_WRITE_BIT;
        return ib;
    }());
    BufferHandle heights = g.import_buffer("heightfield.heights" + tag, persistent(st.heights));
    BufferHandle vis = g.import_buffer("heightfield.sky" + tag, persistent(st.sky));
    BufferHandle radiance = g.import_buffer("heightfield.radiance" + tag, persistent(st.radiance));
    BufferHandle key_buf = with_key ? g.import_buffer("heightfield.key" + tag, persistent(st.key_sh)) : BufferHandle{};
    BufferHandle total = g.import_buffer("heightfield.indirect" + tag, persistent(st.ind_total));
    BufferHandle bounce_a, bounce_b;
    if (t.gi.bounces >= 2) {
        bounce_a = g.import_buffer("heightfield.bounce-a" + tag, persistent(st.ind_a));
        bounce_b = g.import_buffer("heightfield.bounce-b" + tag, persistent(st.ind_b));
    }

    struct Upload { BufferHandle staging, heights; };
    const VkDeviceSize upload_bytes = n0 * sizeof(float);
    const Upload& up = g.add_pass<Upload>(
        "heightfield-upload" + tag,
        [&](graph::Builder& b, Upload& d) {
            d.staging = b.read(staging, Access::transfer_src);
            d.heights = b.write(heights, Access::transfer_dst);
        },
        [upload_bytes](graph::PassContext& pc, const Upload& d) {
            VkBufferCopy region{0, 0, upload_bytes};
            vkCmdCopyBuffer(pc.command_buffer(), pc.buffer(d.staging), pc.buffer(d.heights), 1, &region);
        });
    heights = up.heights;

    // Pyramid levels, one dispatch each (a barrier between levels).
    struct Pyr { BufferHandle buf; };
    auto add_pyramid = [&](const std::string& name, BufferHandle buf, const vk::Pipeline* p) -> BufferHandle {
        const Pyr& d = g.add_pass<Pyr>(
            name, [&](graph::Builder& b, Pyr& d) { d.buf = b.write(buf, Access::storage_read_write_compute); },
            [p, P](graph::PassContext& pc, const Pyr& d) {
                vk::Cmd& cmd = pc.cmd();
                cmd.bind(*p);
                cmd.bindings(vk::Bindings().buffer(0, pc.buffer(d.buf)));
                for (uint32_t l = 1; l < P.levels; ++l) {
                    if (l > 1) cmd.memory_barrier(k_cs, k_rw, k_cs, k_rw);
                    struct { uint32_t so, sw, sd, dof, dw, dd; } push{P.level_offset[l - 1], P.level_w[l - 1],
                                                                      P.level_d[l - 1], P.level_offset[l],
                                                                      P.level_w[l], P.level_d[l]};
                    cmd.push(push);
                    cmd.dispatch_threads(P.level_w[l], P.level_d[l]);
                }
            });
        return d.buf;
    };
    heights = add_pyramid("heightfield-height-pyramid" + tag, heights, pyramid1);

    struct Vis { BufferHandle params, heights, vis, key; };
    const Vis& vd = g.add_pass<Vis>(
        "heightfield-visibility" + tag,
        [&](graph::Builder& b, Vis& d) {
            d.params = b.read(params, Access::storage_read_compute);
            d.heights = b.read(heights, Access::storage_read_compute);
            d.vis = b.write(vis, Access::storage_write_compute);
            // Without the key swath its slot binds the (unwritten there) sky buffer.
            d.key = with_key ? b.write(key_buf, Access::storage_write_compute) : d.vis;
        },
        [visibility, P](graph::PassContext& pc, const Vis& d) {
            vk::Cmd& cmd = pc.cmd();
            cmd.bind(*visibility);
            cmd.bindings(vk::Bindings().buffer(0, pc.buffer(d.params)).buffer(1, pc.buffer(d.heights))
                             .buffer(2, pc.buffer(d.vis)).buffer(3, pc.buffer(d.key)));
            cmd.dispatch_threads(P.rec_w, P.rec_d);
        });
    vis = vd.vis;
    if (with_key) key_buf = vd.key;

    const uint32_t bounces = t.gi.bounces;
    if (bounces == 0) {
        struct Clear { BufferHandle total; };
        const Clear& c = g.add_pass<Clear>(
            "heightfield-clear" + tag, [&](graph::Builder& b, Clear& d) { d.total = b.write(total, Access::transfer_dst); },
            [](graph::PassContext& pc, const Clear& d) { pc.cmd().fill_buffer(pc.buffer(d.total), 0u); });
        total = c.total;
    }
    const uint32_t chunk = heightfield_lights_per_dispatch(P);
    const uint32_t light_count = P.light_count;
    const SceneHandles sh = env.h;
    BufferHandle prev_bounce;  // the previous bounce's indirect SH (bounces >= 2)
    for (uint32_t bounce = 1; bounce <= bounces; ++bounce) {
        const bool from_indirect = bounce > 1;
        GL_TRY_ASSIGN(const vk::Pipeline* bounce_pipe, pipe("heightfield/bounce.comp", from_indirect ? 1u : 0u));
        const uint32_t mode = bounces == 1 ? 0u : (bounce == 1 ? 1u : 2u);
        GL_TRY_ASSIGN(const vk::Pipeline* indirect_pipe, pipe("heightfield/indirect.comp", mode));
        struct Bounce { BufferHandle params, heights, vis, prev, radiance, lights, materials, textures, texels; };
        const std::string b_tag = rt::str(".", bounce, tag);
        const Bounce& bd = g.add_pass<Bounce>(
            "heightfield-bounce" + b_tag,
            [&](graph::Builder& b, Bounce& d) {
                d.params = b.read(params, Access::storage_read_compute);
                d.heights = b.read(heights, Access::storage_read_compute);
                d.vis = b.read(vis, Access::storage_read_compute);
                // The first bounce does not read indirect SH; bind the (unread) visibility buffer in its slot.
                d.prev = from_indirect ? b.read(prev_bounce, Access::storage_read_compute) : d.vis;
                d.radiance = b.write(radiance, Access::storage_read_write_compute);
                d.lights = b.read(sh.lights, Access::storage_read_compute);
                d.materials = b.read(sh.materials, Access::storage_read_compute);
                d.textures = b.read(sh.textures, Access::storage_read_compute);
                d.texels = b.read(sh.texels, Access::storage_read_compute);
            },
            [bounce_pipe, P, from_indirect, chunk, light_count](graph::PassContext& pc, const Bounce& d) {
                vk::Cmd& cmd = pc.cmd();
                cmd.bind(*bounce_pipe);
                cmd.bindings(vk::Bindings()
                                 .buffer(0, pc.buffer(d.params))
                                 .buffer(1, pc.buffer(d.heights))
                                 .buffer(2, pc.buffer(d.vis))
                                 .buffer(3, pc.buffer(d.prev))
                                 .buffer(4, pc.buffer(d.radiance))
                                 .buffer(5, pc.buffer(d.lights))
                                 .buffer(6, pc.buffer(d.materials))
                                 .buffer(7, pc.buffer(d.textures))
                                 .buffer(8, pc.buffer(d.texels)));
                struct { uint32_t first, count, accumulate; } push{0, 0, 0};
                const uint32_t dispatches = from_indirect ? 1u : std::max(1u, (light_count + chunk - 1) / chunk);
                for (uint32_t i = 0; i < dispatches; ++i) {
                    if (i > 0) cmd.memory_barrier(k_cs, k_rw, k_cs, k_rw);
                    push.first = i * chunk;
                    push.count = from_indirect ? 0u : std::min(chunk, light_count - std::min(light_count, i * chunk));
                    push.accumulate = i > 0 ? 1u : 0u;
                    cmd.push(push);
                    cmd.dispatch_threads(P.width, P.depth);
                }
            });
        radiance = add_pyramid("heightfield-radiance-pyramid" + b_tag, bd.radiance, pyramid4);

        struct Ind { BufferHandle params, heights, radiance, total, bounce; };
        BufferHandle bounce_out = bounces >= 2 ? (bounce % 2 == 1 ? bounce_a : bounce_b) : BufferHandle{};
        const Ind& id = g.add_pass<Ind>(
            "heightfield-indirect" + b_tag,
            [&](graph::Builder& b, Ind& d) {
                d.params = b.read(params, Access::storage_read_compute);
                d.heights = b.read(heights, Access::storage_read_compute);
                d.radiance = b.read(radiance, Access::storage_read_compute);
                d.total = b.write(total, mode == 2 ? Access::storage_read_write_compute : Access::storage_write_compute);
                d.bounce = bounce_out.valid() ? b.write(bounce_out, Access::storage_write_compute) : d.total;
            },
            [indirect_pipe, P](graph::PassContext& pc, const Ind& d) {
                vk::Cmd& cmd = pc.cmd();
                cmd.bind(*indirect_pipe);
                cmd.bindings(vk::Bindings()
                                 .buffer(0, pc.buffer(d.params))
                                 .buffer(1, pc.buffer(d.heights))
                                 .buffer(2, pc.buffer(d.radiance))
                                 .buffer(3, pc.buffer(d.total))
                                 .buffer(4, pc.buffer(d.bounce)));
                cmd.dispatch_threads(P.rec_w, P.rec_d);
            });
        total = id.total;
        if (bounce_out.valid()) {
            prev_bounce = id.bounce;
            (bounce % 2 == 1 ? bounce_a : bounce_b) = id.bounce;
        }
    }

    // The key is committed when the last rebuild pass is recorded (not when a plan is only compiled).
    struct Commit { BufferHandle total; };
    HeightfieldCache::Impl::Terrain* state = &st;
    const Commit& cm = g.add_pass<Commit>(
        "heightfield-commit" + tag,
        [&](graph::Builder& b, Commit& d) { d.total = b.write(total, Access::storage_read_write_compute); },
        [state, key](graph::PassContext&, const Commit&) {
            state->key = *key;
            state->built = true;
        });
    total = cm.total;
    return TerrainPasses{params, heights, vis, total, key_buf};
}

}  // namespace

rt::Result<HeightfieldOutputs> add_heightfield(graph::FrameGraph& g, PassEnv& env, const GBuffer& gb,
                                              HeightfieldCache& cache) {
    const FrameSnapshot& snap = env.snap;
    HeightfieldOutputs out;
    if (snap.terrains.empty() || !snap.terrains[0].gi.enabled) return out;
    HeightfieldCache::Impl& impl = cache.impl();
    while (impl.terrains.size() < snap.terrains.size())
        impl.terrains.push_back(std::make_unique<HeightfieldCache::Impl::Terrain>());

    for (size_t ti = 0; ti < snap.terrains.size(); ++ti) {
        const TerrainSnapshot& t = snap.terrains[ti];
        HeightfieldCache::Impl::Terrain& st = *impl.terrains[ti];
        const std::string tag = ti == 0 ? std::string() : rt::str("#", ti);
        st.params = heightfield_params(snap, t);
        const shared::HfParams P = st.params;
        auto key = std::make_shared<const Key>(make_key(snap, t));
        st.rebuilt = !st.built || !(st.key == *key);

        const size_t entries = heightfield_pyramid_entries(P), receivers = heightfield_receivers(P);
        const size_t sh_bytes = receivers * 9 * sizeof(glm::vec3);
        auto ensure = [&](vk::Buffer& b, size_t bytes, const char* name, vk::MemoryUsage mem = vk::MemoryUsage::gpu) {
            return HeightfieldCache::Impl::ensure(env.ctx, b, bytes, mem, name + tag);
        };
        if (st.rebuilt) {
            GL_TRY(ensure(st.staging, size_t(P.width) * P.depth * sizeof(float), "heightfield.staging",
                          vk::MemoryUsage::upload));
            GL_TRY(ensure(st.heights, entries * sizeof(float), "heightfield.heights"));
            GL_TRY(ensure(st.radiance, entries * sizeof(glm::vec4), "heightfield.radiance"));
            GL_TRY(ensure(st.sky, sh_bytes, "heightfield.sky"));
            GL_TRY(ensure(st.ind_total, sh_bytes, "heightfield.indirect"));
            if (P.key_azimuths > 0) {
                GL_TRY(ensure(st.key_sh, sh_bytes, "heightfield.key"));
            } else {
                st.key_sh.reset();
            }
            if (t.gi.bounces >= 2) {
                GL_TRY(ensure(st.ind_a, sh_bytes, "heightfield.bounce-a"));
                GL_TRY(ensure(st.ind_b, sh_bytes, "heightfield.bounce-b"));
            } else {
                st.ind_a.reset();
                st.ind_b.reset();
            }
        }
        // The constants, every frame (the shading pass reads the instance id, which may move).
        static_assert(sizeof(shared::HfParams) <= 65536, "vkCmdUpdateBuffer limit");
        GL_TRY(ensure(st.constants, sizeof(shared::HfParams), "heightfield.params"));
        BufferHandle params = g.import_buffer("heightfield.params" + tag, persistent(st.constants));
        struct Params { BufferHandle params; };
        const Params& pd = g.add_pass<Params>(
            "heightfield-params" + tag,
            [&](graph::Builder& b, Params& d) { d.params = b.write(params, Access::transfer_dst); },
            [P](graph::PassContext& pc, const Params& d) {
                vkCmdUpdateBuffer(pc.command_buffer(), pc.buffer(d.params), 0, sizeof(P), &P);
            });
        params = pd.params;

        BufferHandle vis, indirect, key_buf;
        const bool with_key = P.key_azimuths > 0;
        if (st.rebuilt) {
            GL_TRY_ASSIGN(TerrainPasses tp, add_rebuild(g, env, st, t, key, params, tag));
            vis = tp.vis;
            indirect = tp.indirect;
            key_buf = tp.key;
        } else {
            vis = g.import_buffer("heightfield.sky" + tag, persistent(st.sky));
            indirect = g.import_buffer("heightfield.indirect" + tag, persistent(st.ind_total));
            if (with_key) key_buf = g.import_buffer("heightfield.key" + tag, persistent(st.key_sh));
        }
        GL_TRY_ASSIGN(const vk::Pipeline* shade, env.pipelines.compute(
                                                     rt::str("heightfield/shade.comp:", with_key ? 1 : 0),
                                                     [&] {
                                                         vk::ComputePipelineDesc d{"heightfield/shade.comp"};
                                                         d.spec.set(0, with_key ? 1u : 0u);
                                                         return d;
                                                     }()));

        struct Shade {
            BufferHandle params, vis, indirect, key;
            ImageHandle ids, position, normal, albedo, gi, sky, ind, key_image;
        };
        const bool first = ti == 0;
        const Shade& sd = g.add_pass<Shade>(
            "heightfield-shade" + tag,
            [&](graph::Builder& b, Shade& d) {
                d.params = b.read(params, Access::storage_read_compute);
                d.vis = b.read(vis, Access::storage_read_compute);
                d.indirect = b.read(indirect, Access::storage_read_compute);
                d.ids = b.read(gb.ids, Access::storage_read_compute);
                d.position = b.read(gb.position, Access::storage_read_compute);
                d.normal = b.read(gb.normal, Access::storage_read_compute);
                d.albedo = b.read(gb.albedo, Access::storage_read_compute);
                auto image = [&](const char* name, ImageHandle prev) {
                    return first ? b.write(b.create_image(name, {VK_FORMAT_R32G32B32A32_SFLOAT}),
                                           Access::storage_write_compute)
                                 : b.write(prev, Access::storage_read_write_compute);
                };
                d.gi = image("terrain.gi", out.gi);
                d.sky = image("terrain.sky", out.sky);
                d.ind = image("terrain.indirect", out.indirect);
                // Without the key swath its slots bind buffers/images the shader leaves alone.
                d.key = with_key ? b.read(key_buf, Access::storage_read_compute) : d.vis;
                if (with_key) {
                    d.key_image = out.key.valid() ? b.write(out.key, Access::storage_read_write_compute)
                                                  : b.write(b.create_image("terrain.key", {VK_FORMAT_R32G32B32A32_SFLOAT}),
                                                            Access::storage_write_compute);
                }
            },
            [shade, first](graph::PassContext& pc, const Shade& d) {
                vk::Cmd& cmd = pc.cmd();
                cmd.bind(*shade);
                cmd.bindings(vk::Bindings()
                                 .buffer(0, pc.buffer(d.params))
                                 .buffer(1, pc.buffer(d.vis))
                                 .buffer(2, pc.buffer(d.indirect))
                                 .storage_image(3, pc.view(d.ids))
                                 .storage_image(4, pc.view(d.position))
                                 .storage_image(5, pc.view(d.normal))
                                 .storage_image(6, pc.view(d.albedo))
                                 .storage_image(7, pc.view(d.gi))
                                 .storage_image(8, pc.view(d.sky))
                                 .storage_image(9, pc.view(d.ind))
                                 .buffer(10, pc.buffer(d.key))
                                 .storage_image(11, pc.view(d.key_image.valid() ? d.key_image : d.gi)));
                const VkExtent2D ext = pc.output_size();
                struct { uint32_t w, h, accumulate; } push{ext.width, ext.height, first ? 0u : 1u};
                cmd.push(push);
                cmd.dispatch_threads(ext.width, ext.height);
            });
        out.gi = sd.gi;
        out.sky = sd.sky;
        out.indirect = sd.ind;
        if (with_key) out.key = sd.key_image;
    }
    return out;
}

}  // namespace render::passes
