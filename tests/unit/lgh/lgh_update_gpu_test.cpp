// Dynamic LGH update on the GPU (issue D1, render/lgh/update.h), validation layer on: after random sequences of
// changes (an emitter's VPLs moved, scattered moves, removals, additions, an emitter dimmed; invalid VPLs present)
// the updated hierarchy is bit-identical to a fresh GPU build of the same VPLs on the same grid (header, keys,
// fixed-point sums, grid lights) and to the CPU updater fed the same changes; the per-cell counts equal the
// VPLs'; a change the grid cannot take (a VPL outside the root cell, a removal of an unknown VPL) rebuilds and
// says why, and the rebuilt hierarchy is again a fresh build's.
#include <gtest/gtest.h>

#include <cstring>
#include <random>

#include "render/cpu/lgh_update.h"
#include "render/lgh/update.h"
#include "tests/support/gpu_test.h"
#include "tests/unit/lgh/lgh_check.h"

namespace {

using lgh_test::Built;
using render::lgh::Accumulation;
using render::lgh::GpuLghUpdater;
using render::lgh::LghGrid;
using render::lgh::LghParams;

// The same header apart from the build's own statistics (heavy cells: an update does not gather by cell).
void expect_same_header(shared::LghHeader a, shared::LghHeader b) {
    a.heavy_vertices = a.heavy_chunks = b.heavy_vertices = b.heavy_chunks = 0;
    EXPECT_EQ(std::memcmp(&a, &b, sizeof(a)), 0) << lgh_test::compare_headers(a, b);
}

class LghUpdateGpu : public test::GpuTest {
protected:
    // Uploads a VPL array (at least one slot) as a buffer of shared::Vpl.
    render::vk::Buffer upload(const std::vector<shared::Vpl>& v) {
        auto b = render::lgh::upload_vpls(ctx(), v, uint32_t(v.size()), uint32_t(std::max<size_t>(v.size(), 1)));
        EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
        return b.ok() ? std::move(b->vpls) : render::vk::Buffer{};
    }
    // What the updater's storage holds now.
    Built updated(GpuLghUpdater& up) {
        auto b = lgh_test::download(ctx(), up.storage(), up.header());
        EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
        return b.ok() ? std::move(*b) : Built{};
    }
    // A fresh GPU build of `vpls` on the grid of `h`.
    Built fresh(const std::vector<shared::Vpl>& vpls, const shared::LghHeader& h) {
        LghParams p;
        p.accumulation = Accumulation::fixed64;
        LghGrid grid;
        grid.mode = LghGrid::Mode::given;
        grid.given = h;
        auto b = lgh_test::build_gpu(ctx(), vpls, p, 0, -1, grid);
        EXPECT_TRUE(b.ok()) << (b.ok() ? "" : b.error().message);
        return b.ok() ? std::move(*b) : Built{};
    }
    void expect_fresh(GpuLghUpdater& up, const std::vector<shared::Vpl>& vpls, const std::string& when) {
        SCOPED_TRACE(when);
        const Built a = updated(up), b = fresh(vpls, up.header());
        expect_same_header(a.header, b.header);
        EXPECT_EQ(lgh_test::compare(a, b, 0.0), "");
        ASSERT_EQ(a.lights.size(), b.lights.size());
        EXPECT_EQ(std::memcmp(a.lights.data(), b.lights.data(), a.lights.size() * sizeof(shared::GridLight)), 0);
        expect_instance_lights(up, a);
    }
    // The instance buffer the splat draws (after an update: a light per vertex slot): each stored vertex has a slot
    // of its own, and nothing emits but the lights at those slots — a vanished vertex's slot holds an empty light.
    void expect_instance_lights(GpuLghUpdater& up, const Built& a) {
        const render::lgh::LghStorage& st = up.storage();
        auto raw = st.read_instance_lights(ctx(), up.header());
        auto slots = st.read_slots(ctx(), up.header());
        ASSERT_TRUE(raw.ok() && slots.ok());
        EXPECT_EQ(slots->size(), a.keys.size());
        std::vector<uint8_t> live(raw->size(), 0);
        for (uint32_t slot : *slots) {
            ASSERT_LT(slot, raw->size()) << "the header's lights cover every slot in use";
            EXPECT_EQ(live[slot], 0) << "slot " << slot << " taken twice";
            live[slot] = 1;
        }
        size_t emitting = 0;
        for (size_t i = 0; i < raw->size(); ++i) {
            const bool emits = shared::lgh_light_emits((*raw)[i]);
            if (!live[i]) {
                EXPECT_FALSE(emits) << "a light at unused slot " << i;
            }
            emitting += emits ? 1 : 0;
        }
        EXPECT_EQ(emitting, a.lights.size());
    }
};

TEST_F(LghUpdateGpu, RandomChangesEqualAFreshBuildAndTheCpuUpdaterBitForBit) {
    for (uint32_t seed : {1u, 2u}) {
        std::mt19937 rng(seed);
        const glm::vec3 lo(-2.0f, 0.0f, -1.0f), hi(3.0f, 2.5f, 1.5f);
        const uint32_t emitters = 12;
        std::vector<shared::Vpl> vpls;
        for (uint32_t e = 0; e < emitters; ++e) {   // each emitter's VPLs around its own spot
            const glm::vec3 c = lgh_test::make_vpl(rng, lo, hi).position;
            for (int i = 0; i < 300; ++i) {
                shared::Vpl v = lgh_test::make_vpl(rng, glm::max(lo, c - 0.4f), glm::min(hi, c + 0.4f));
                v.emitter = e;
                vpls.push_back(v);
            }
        }
        vpls[5].position.x = std::nanf("");   // invalid VPLs are skipped by the build and the update alike
        vpls[9].flux.y = -1.0f;
        // Slots for the VPLs the steps add (the count word says how many are used).
        const uint32_t capacity = uint32_t(vpls.size()) + 2000;
        auto all = render::lgh::upload_vpls(ctx(), vpls, uint32_t(vpls.size()), capacity);
        ASSERT_TRUE(all.ok()) << all.error().message;
        GpuLghUpdater up(ctx(), test::pipeline_cache(ctx()));
        auto built = up.build(all->vpls, all->count, capacity);
        ASSERT_TRUE(built.ok()) << built.error().message;
        auto cpu = render::cpu::CpuLghUpdater::build(vpls);
        ASSERT_TRUE(cpu.ok()) << cpu.error().message;
        expect_fresh(up, vpls, "initial build");
        EXPECT_EQ(lgh_test::compare(updated(up), cpu->lgh(), 0.0), "") << "the CPU updater's grid and sums";

        std::vector<shared::Vpl> removed, added;
        uint32_t layout_changes = 0, in_place = 0, paired_steps = 0;
        for (int step = 0; step < 10; ++step) {
            lgh_test::random_change(rng, vpls, removed, added, lo, hi, emitters);
            ASSERT_LE(vpls.size(), capacity);
            auto next = render::lgh::upload_vpls(ctx(), vpls, uint32_t(vpls.size()), capacity);
            ASSERT_TRUE(next.ok()) << next.error().message;
            const render::vk::Buffer rb = upload(removed), ab = upload(added);
            // Moves and dimming change VPLs in place (added[i] replaces removed[i]): the paired path; removals and
            // additions the unpaired one.
            const bool paired = !removed.empty() && removed.size() == added.size();
            paired_steps += paired ? 1 : 0;
            auto st = up.update(rb, uint32_t(removed.size()), ab, uint32_t(added.size()), next->vpls, next->count, capacity,
                                paired);
            ASSERT_TRUE(st.ok()) << st.error().message;
            // Only the storage may be too small for the vertices the changes add (it then grows and rebuilds on the
            // same grid); small changes inside the margin never need another grid.
            if (st->rebuilt) {
                EXPECT_NE(st->reason.find("vertices, the storage holds"), std::string::npos) << st->reason;
            }
            in_place += st->rebuilt ? 0 : 1;
            layout_changes += (st->status & render::lgh::k_update_layout_changed) ? 1 : 0;
            const std::string when = rt::str("seed ", seed, " step ", step);
            expect_fresh(up, vpls, when);
            auto cs = cpu->update(removed, added, vpls);
            ASSERT_TRUE(cs.ok()) << cs.error().message;
            EXPECT_EQ(lgh_test::compare(updated(up), cpu->lgh(), 0.0), "") << when << ": GPU vs CPU update";
        }
        EXPECT_GE(in_place, 8u) << "the storage's room (1.5x) takes most changes";
        EXPECT_GT(paired_steps, 0u);
        EXPECT_LT(paired_steps, 10u);
        EXPECT_GT(layout_changes, 0u) << "moves occupy and empty cells";
        EXPECT_LT(layout_changes, 10u) << "dimming keeps the occupancy";

        // The per-cell counts are the VPLs' (what decides a cell's occupancy).
        auto counts = up.state().read_counts(ctx());
        ASSERT_TRUE(counts.ok()) << counts.error().message;
        std::vector<uint32_t> expect(counts->size(), 0);
        const shared::LghHeader& h = up.header();
        const uint32_t r = h.level[0].res - 1;
        for (const shared::Vpl& v : vpls) {
            if (!shared::lgh_vpl_valid(v.position, v.flux)) continue;
            glm::vec3 f;
            const glm::uvec3 c = shared::lgh_locate(v.position, h.origin, h.inv_h1, h.level[0].res, f);
            ++expect[c.x + r * (c.y + r * c.z)];
        }
        EXPECT_EQ(*counts, expect);
    }
}

TEST_F(LghUpdateGpu, ChangesTheGridCannotTakeRebuildAndSayWhy) {
    std::mt19937 rng(4);
    const glm::vec3 lo(0.0f), hi(1.0f);
    std::vector<shared::Vpl> vpls;
    for (int i = 0; i < 2000; ++i) vpls.push_back(lgh_test::make_vpl(rng, lo, hi));
    const uint32_t capacity = 2100;
    auto all = render::lgh::upload_vpls(ctx(), vpls, uint32_t(vpls.size()), capacity);
    ASSERT_TRUE(all.ok()) << all.error().message;
    GpuLghUpdater up(ctx(), test::pipeline_cache(ctx()));
    ASSERT_TRUE(up.build(all->vpls, all->count, capacity).ok());
    const shared::LghHeader before = up.header();

    // A VPL moved far outside the root cell (margin 0.25 of a 1 m box).
    std::vector<shared::Vpl> removed{vpls[3]};
    vpls[3].position += glm::vec3(5.0f, 0.0f, 0.0f);
    std::vector<shared::Vpl> added{vpls[3]};
    auto next = render::lgh::upload_vpls(ctx(), vpls, uint32_t(vpls.size()), capacity);
    ASSERT_TRUE(next.ok());
    auto st = up.update(upload(removed), 1, upload(added), 1, next->vpls, next->count, capacity);
    ASSERT_TRUE(st.ok()) << st.error().message;
    EXPECT_TRUE(st->rebuilt);
    EXPECT_NE(st->status & render::lgh::k_update_outside_root, 0u);
    EXPECT_NE(st->reason.find("outside the root cell"), std::string::npos) << st->reason;
    EXPECT_GT(up.header().root_size, before.root_size) << "the rebuild's grid holds the moved VPL";
    expect_fresh(up, vpls, "after the bounds rebuild");

    // A removal of a VPL that is not in the hierarchy (a cell that holds none).
    shared::Vpl stranger = lgh_test::make_vpl(rng, lo, hi);
    stranger.position = glm::vec3(1.05f, 1.05f, -0.1f);
    auto st2 = up.update(upload({stranger}), 1, upload({}), 0, next->vpls, next->count, capacity);
    ASSERT_TRUE(st2.ok()) << st2.error().message;
    EXPECT_TRUE(st2->rebuilt);
    EXPECT_NE(st2->status & render::lgh::k_update_unknown_removal, 0u);
    EXPECT_NE(st2->reason.find("holds none"), std::string::npos) << st2->reason;
    expect_fresh(up, vpls, "after the unknown-removal rebuild");

    // Dimming every VPL by half: no cell changes, nothing rebuilt.
    std::vector<shared::Vpl> dimmed = vpls;
    for (shared::Vpl& v : dimmed) v.flux *= 0.5f;
    auto third = render::lgh::upload_vpls(ctx(), dimmed, uint32_t(dimmed.size()), capacity);
    ASSERT_TRUE(third.ok());
    auto st3 = up.update(next->vpls, uint32_t(vpls.size()), third->vpls, uint32_t(dimmed.size()), third->vpls,
                         third->count, capacity);
    ASSERT_TRUE(st3.ok()) << st3.error().message;
    EXPECT_FALSE(st3->rebuilt) << st3->reason;
    EXPECT_EQ(st3->status, 0u);
    expect_fresh(up, dimmed, "after dimming");
}

// Vertices keep their slots; a vanished vertex's slot goes on the free list and a new vertex takes it. An emitter
// moved back and forth (cells emptied and occupied at every step) therefore never needs more slots than its second
// step did, and never outgrows the storage's room (without reuse every step would hand out new slots). Some vertices
// do not emit, so the build's compacted lights are not already one per vertex: the first update lays them out.
TEST_F(LghUpdateGpu, AnEmitterMovedBackAndForthReusesTheFreedSlots) {
    std::mt19937 rng(5);
    const glm::vec3 lo(-2.0f, 0.0f, -1.0f), hi(3.0f, 2.5f, 1.5f);
    std::vector<shared::Vpl> vpls;
    for (uint32_t e = 0; e < 8; ++e) {
        const glm::vec3 c = lgh_test::make_vpl(rng, lo + 0.5f, hi - 0.5f).position;
        for (int i = 0; i < 400; ++i) {
            shared::Vpl v = lgh_test::make_vpl(rng, c - 0.3f, c + 0.3f);
            v.emitter = e;
            if (e == 1) v.flux = glm::vec3(0.0f);   // valid VPLs of no flux: vertices that weigh but do not emit
            vpls.push_back(v);
        }
    }
    const uint32_t capacity = uint32_t(vpls.size());
    auto all = render::lgh::upload_vpls(ctx(), vpls, capacity, capacity);
    ASSERT_TRUE(all.ok()) << all.error().message;
    GpuLghUpdater up(ctx(), test::pipeline_cache(ctx()));
    ASSERT_TRUE(up.build(all->vpls, all->count, capacity).ok());
    ASSERT_LT(up.header().lights, up.header().vertices) << "the build compacted the emitting vertices' lights";
    uint32_t slots_after_two = 0;
    for (int step = 1; step <= 16; ++step) {
        std::vector<shared::Vpl> removed, added;
        const glm::vec3 by(step % 2 ? 0.2f : -0.2f, 0.0f, 0.1f * (step % 2 ? 1.0f : -1.0f));
        for (shared::Vpl& v : vpls) {
            if (v.emitter != 3) continue;
            removed.push_back(v);
            v.position += by;
            added.push_back(v);
        }
        auto next = render::lgh::upload_vpls(ctx(), vpls, capacity, capacity);
        ASSERT_TRUE(next.ok());
        auto st = up.update(upload(removed), uint32_t(removed.size()), upload(added), uint32_t(added.size()),
                            next->vpls, next->count, capacity, true);
        ASSERT_TRUE(st.ok()) << st.error().message;
        ASSERT_FALSE(st->rebuilt) << "step " << step << ": " << st->reason;
        EXPECT_NE(st->status & render::lgh::k_update_layout_changed, 0u) << "the emitter empties and occupies cells";
        // The header's lights after an update: the slots handed out.
        if (step == 2) slots_after_two = up.header().lights;
        if (step > 2 && step % 2 == 0) {
            EXPECT_EQ(up.header().lights, slots_after_two) << "step " << step;
        }
        if (step % 4 == 0) expect_fresh(up, vpls, rt::str("step ", step));
    }
    EXPECT_GT(slots_after_two, up.header().vertices) << "some slots are free (their lights empty)";
}

TEST_F(LghUpdateGpu, FloatSumsAreRefused) {
    render::lgh::LghStorage storage;
    render::lgh::LghUpdateState state;
    render::graph::FrameGraph g(1, 1);
    LghParams p;   // float32
    auto r = render::lgh::add_lgh_update(g, render::lgh::LghEnv{ctx(), test::pipeline_cache(ctx())}, {}, storage, state, p);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("fixed-point"), std::string::npos) << r.error().message;
}

}  // namespace
