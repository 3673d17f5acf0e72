// GL tests of the tiled method's tile lists and of the cross-bilateral filter, on hand-built inputs.
//   Lists: read back every list of a small scene (each sub-tile's, and with halfZLists each Modified HalfZ
//   half's; a glossy group's over its member classes' pixels) and compare them as sets with a CPU run of the same tests (test_shared.h's slcMakeRegion,
//   slcCullBoundBoxesApart, slcVplInRegion and slcVplMissesBox over slcMakeCullBound: a sub-tile's or
//   half's list holds the VPLs whose boxes meet the tile region's, that reach its own region, and whose
//   tangent plane and lobe miss neither the tile's nor its own box of receivers);
//   hierarchical and flat culling give the same lists; the tight-sphere lists are subsets of the sphere
//   lists; every list holds every VPL that passes the exact roulette test at one of its pixels.
//   Filter: on a flat wall, filtered K = 8 is closer to the K = 1 reference than unfiltered; across a depth
//   edge it does not bleed.
#include "hand_built_inputs.h"
#include "vpl_record.h"
#include "test_shared.h"

#include <slc/debug.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <set>

namespace {

using slctest::RsmTexel;

// What one comparison of every captured list with the CPU's tests counted.
struct ListCounts {
    int compared = 0, borderline = 0, contributing = 0, ellipsoidSmaller = 0, behind = 0, outOfReach = 0;
    int groupCompared = 0;  // decisions on glossy lists that serve more than one class (glossy groups)
};

// What the filter does at an edge between columns 31 and 32 of a 64 x 64 frame.
struct EdgeBleed {
    double contrast = 0.0;  // the largest ratio of column 31's unfiltered E to column 32's over the rows
    double worst = 0.0;     // the largest relative change the filter makes in the four columns from `first`
};

class TiledListGLTest : public slctest::HandBuiltGLTest {
protected:
    ListCounts compareListsWithCpuTests(int interleave, int glossyInterleave);
    // `reference` (K = 1) over the G-buffer made, an RSM of random VPLs above it, with the filter and without.
    EdgeBleed filterBleed(int first);
};

std::vector<RsmTexel> randomVpls(int count, unsigned seed, float height, bool glossy) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<RsmTexel> texels;
    for (int i = 0; i < count; ++i) {
        RsmTexel t;
        t.position = {unit(rng) * 4 - 2, unit(rng) * 4 - 2, height + unit(rng)};
        t.normal = glm::normalize(glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, -1.5f));
        t.flux = glm::vec3(0.2f + unit(rng), 0.2f + unit(rng), 0.2f + unit(rng)) * 0.5f;
        t.base = {0.3f + 0.7f * unit(rng), 0.3f + 0.7f * unit(rng), 0.3f + 0.7f * unit(rng)};
        t.roughness = glossy ? 0.15f + 0.5f * unit(rng) : 1.0f;
        t.metallic = glossy && unit(rng) < 0.6f ? 1.0f : 0.0f;
        t.specular = glossy ? 1.0f : 0.0f;
        texels.push_back(t);
    }
    return texels;
}

// Renders the scene below at K = interleave and K_g = glossyInterleave with every bound, sub-tile and halfZ
// lists, flat and hierarchical culling, and checks every list against the CPU's tests.
ListCounts TiledListGLTest::compareListsWithCpuTests(int interleave, int glossyInterleave) {
    // Camera at z = 4 looking down −z at two planes: z = 0 on the left, z = −2 on the right, so tiles on the
    // edge have two depth clusters (Modified HalfZ's two ranges), and sub-tiles one each.
    lookDownZ();
    const int size = 64;
    makeGbuffer(size, [&](int x, int) { return windowDepthOf(x < 27 ? 4.0f : 6.0f); });
    // Every fourth VPL faces away from the planes: only the tangent-plane test culls it from lists its
    // bound reaches.
    std::vector<RsmTexel> texels = randomVpls(64, 9, 0.3f, true);
    for (std::size_t i = 0; i < texels.size(); i += 4) texels[i].normal.z = -texels[i].normal.z;
    makeRsm(8, texels);
    const glm::vec3 lightDirection(0.2f, -0.1f, 1.0f);

    slc::Settings s;
    s.method = slc::Method::Tiled;
    s.vplSites = 64;
    s.interleave = interleave;
    s.glossyInterleave = glossyInterleave;
    s.tile = 8;
    s.delta = 0.05f;
    s.filter = false;
    slc::debug::setCaptureTileLists(*mSlc, true);
    // Lists by (halfZ, bound); hierarchical culling, and flat for comparison.
    std::map<std::pair<bool, slc::Bound>, std::vector<slc::debug::TileList>> lists;
    std::vector<slc::Vpl> vpls;
    for (bool halfZ : {false, true})
        for (slc::Bound bound : {slc::Bound::Sphere, slc::Bound::TightSphere, slc::Bound::Ellipsoid}) {
            s.bound = bound;
            s.halfZLists = halfZ;
            s.flatCulling = true;
            mSlc->render(inputs(lightDirection), s, mOut.id());
            const std::vector<slc::debug::TileList> flat = slc::debug::tileLists(*mSlc);
            s.flatCulling = false;
            mSlc->render(inputs(lightDirection), s, mOut.id());
            const std::vector<slc::debug::TileList> hierarchical = slc::debug::tileLists(*mSlc);
            EXPECT_EQ(flat.size(), hierarchical.size());
            for (std::size_t i = 0; i < std::min(flat.size(), hierarchical.size()); ++i)
                EXPECT_EQ(flat[i].vplIndices, hierarchical[i].vplIndices) << "coarse culling dropped or added a VPL";
            lists[std::make_pair(halfZ, bound)] = hierarchical;
            vpls = mSlc->dumpVpls();
        }
    using namespace slc::shared;
    // The VPL records by (class, kind, index) as the GPU stores them.
    std::map<std::tuple<int, bool, int>, SlcVpl> records;
    for (const slc::Vpl& v : vpls) records[{v.interleaveClass, v.glossy, v.classIndex}] = slctest::toRecord(v);
    const int edge = (s.tile + SLC_SUB_TILES_PER_SIDE - 1) / SLC_SUB_TILES_PER_SIDE;
    // The region of a set of pixels, from their receivers' view-space positions exactly as
    // slc_tiled_slots.glsl reduces them; empty when no pixel has geometry.
    auto regionOf = [&](const std::vector<std::pair<glm::ivec2, float>>& pixels) -> std::optional<SlcRegion> {
        if (pixels.empty()) return std::nullopt;
        float lo = 1e30f, hi = 0.0f;
        vec2 slopeLo(1e30f), slopeHi(-1e30f);
        for (const auto& [px, d] : pixels) {
            const vec3 p = vec3(mView * glm::vec4(reconstruct(px.x, px.y), 1.0f));
            const vec2 slope = vec2(p) / -p.z;
            lo = std::min(lo, d), hi = std::max(hi, d);
            slopeLo = glm::min(slopeLo, slope), slopeHi = glm::max(slopeHi, slope);
        }
        return slcMakeRegionFromSlopes(slopeLo, slopeHi, lo, hi);
    };
    // Their box of world positions (slcVplMissesBox), as the slots hold it.
    auto boxOf = [&](const std::vector<std::pair<glm::ivec2, float>>& pixels) {
        std::pair<vec3, vec3> box(vec3(3.0e38f), vec3(-3.0e38f));
        for (const auto& [px, d] : pixels) {
            const vec3 x = reconstruct(px.x, px.y);
            box.first = glm::min(box.first, x), box.second = glm::max(box.second, x);
        }
        return box;
    };
    ListCounts n;
    auto& [compared, borderline, contributing, ellipsoidSmaller, behind, outOfReach, groupCompared] = n;
    for (const auto& [key, tileLists] : lists) {
        const auto [halfZ, bound] = key;
        const int boundMode = bound == slc::Bound::Sphere        ? SLC_BOUND_SPHERE
                              : bound == slc::Bound::TightSphere ? SLC_BOUND_TIGHT_SPHERE
                                                                 : SLC_BOUND_ELLIPSOID;
        for (const slc::debug::TileList& list : tileLists) {
            // The classes whose pixels walk the list: the class, or every member of its glossy group, whose
            // VPLs are the group's canonical class's.
            const std::uint32_t kind = list.glossy ? SLC_KIND_GLOSSY : SLC_KIND_DIFFUSE;
            const int ownerClass =
                slcListOwnerClass(kind, slcListOwner(kind, list.interleaveClass, s.interleave, s.glossyInterleave),
                                  s.interleave, s.glossyInterleave);
            const int members = s.interleave / slcListInterleave(kind, s.interleave, s.glossyInterleave);
            // Each member's pixels of the tile (global pixel and view depth, as the shader has them), and of
            // them this list's: its sub-tile's, or its half's by the member's own split depth.
            std::vector<std::pair<glm::ivec2, float>> tilePixels, mine;
            for (int m = 0; m < members * members; ++m) {
                const int k = slcGroupMember(ownerClass, m, s.interleave,
                                             slcListInterleave(kind, s.interleave, s.glossyInterleave));
                std::vector<std::pair<glm::ivec2, float>> pixels;
                std::vector<glm::ivec2> local;
                for (int j = 0; j < s.tile; ++j)
                    for (int i = 0; i < s.tile; ++i) {
                        const glm::ivec2 p =
                            (glm::ivec2(list.tileX, list.tileY) * s.tile + glm::ivec2(i, j)) * s.interleave +
                            glm::ivec2(k % s.interleave, k / s.interleave);
                        if (p.x >= size || p.y >= size) continue;
                        pixels.push_back({p, -(mView * glm::vec4(reconstruct(p.x, p.y), 1.0f)).z});
                        local.push_back({i, j});
                    }
                float minZ = 1e30f, maxZ = 0.0f;
                for (const auto& [p, d] : pixels) minZ = std::min(minZ, d), maxZ = std::max(maxZ, d);
                const float halfZValue = 0.5f * (minZ + maxZ);
                for (std::size_t i = 0; i < pixels.size(); ++i) {
                    const bool inList =
                        halfZ ? (pixels[i].second < halfZValue ? 0 : 1) == list.half
                              : (local[i].y / edge) * SLC_SUB_TILES_PER_SIDE + local[i].x / edge == list.subTile;
                    if (inList) mine.push_back(pixels[i]);
                }
                tilePixels.insert(tilePixels.end(), pixels.begin(), pixels.end());
            }
            const std::set<std::uint32_t> gpu(list.vplIndices.begin(), list.vplIndices.end());
            // Both: the tile's region (the tile level) and the list's own (its sub-tile's or half's).
            std::vector<SlcRegion> regions;
            auto whole = regionOf(tilePixels);
            auto part = regionOf(mine);
            if (whole && part) regions = {*whole, *part};
            const std::pair<vec3, vec3> boxes[2] = {boxOf(tilePixels), boxOf(mine)};
            if (regions.empty()) continue;  // no pixel walks this list; its contents are never read
            for (const auto& [rkey, record] : records) {
                if (std::get<0>(rkey) != ownerClass || std::get<1>(rkey) != list.glossy) continue;
                const auto index = std::uint32_t(std::get<2>(rkey));
                const bool inGpu = gpu.count(index) != 0;
                // Borderline: the decision flips when the bound changes by ±1e-4; CPU and GPU float may differ.
                SlcVpl bigger = record, smaller = record;
                for (SlcVpl* v : {&bigger, &smaller}) {
                    const float f = v == &bigger ? 1.0001f : 0.9999f;
                    v->centerExtent.w *= f;
                    v->axisB.w *= f;
                    v->fluxRange.w *= f;
                }
                // The bound's boxes meet the tile region's, the bound reaches the list's region, and neither box
                // of receivers lies wholly behind the VPL's tangent plane or out of its lobe's reach.
                const SlcCullBound exact = slcMakeCullBound(record, mView, boundMode),
                                   grown = slcMakeCullBound(bigger, mView, boundMode),
                                   shrunk = slcMakeCullBound(smaller, mView, boundMode);
                const SlcRegion& tileRegion = regions.front();
                const vec2 tileExtents(tileRegion.d0, tileRegion.d1);
                const bool reaches = !slcCullBoundBoxesApart(shrunk, tileRegion.slopes, tileExtents) &&
                                     slcVplInRegion(smaller, mView, boundMode, regions.back());
                bool a = !slcCullBoundBoxesApart(grown, tileRegion.slopes, tileExtents) &&
                         slcVplInRegion(bigger, mView, boundMode, regions.back());
                bool b = reaches, lit = true;
                for (const auto& [lo, hi] : boxes) {
                    lit = lit && !slcVplMissesBox(exact, lo, hi);
                    a = a && !slcVplMissesBox(grown, lo, hi);
                    b = b && !slcVplMissesBox(shrunk, lo, hi);
                }
                // A glossy VPL has no lobe test: what the box test culls of it lies behind its tangent plane.
                behind += reaches && !lit && list.glossy ? 1 : 0;
                outOfReach += reaches && !lit && !list.glossy ? 1 : 0;
                if (a != b) {
                    ++borderline;
                } else {
                    EXPECT_EQ(inGpu, a) << slc::toString(bound) << (halfZ ? " half " : " sub-tile ")
                                        << (halfZ ? list.half : list.subTile) << " class " << list.interleaveClass
                                        << " tile " << list.tileX << "," << list.tileY << " VPL " << index;
                    ++compared;
                    groupCompared += members > 1 ? 1 : 0;
                }
                // Every VPL that passes the roulette at a pixel of this list is on it.
                for (const auto& [p, d] : mine)
                    if (slcEvaluateVpl(record, reconstruct(p.x, p.y), vec3(0, 0, 1), s.delta, true, false).passed) {
                        EXPECT_TRUE(inGpu) << "contributing VPL " << index << " missing, " << slc::toString(bound);
                        ++contributing;
                        break;
                    }
            }
        }
    }
    // Tight sphere ⊆ sphere, list by list; the ellipsoid's lists are usually smaller still.
    for (bool halfZ : {false, true}) {
        const auto& sphere = lists[std::make_pair(halfZ, slc::Bound::Sphere)];
        const auto& tight = lists[std::make_pair(halfZ, slc::Bound::TightSphere)];
        const auto& ellipsoid = lists[std::make_pair(halfZ, slc::Bound::Ellipsoid)];
        EXPECT_EQ(sphere.size(), tight.size());
        EXPECT_EQ(sphere.size(), ellipsoid.size());
        for (std::size_t i = 0; i < std::min({sphere.size(), tight.size(), ellipsoid.size()}); ++i) {
            const std::set<std::uint32_t> big(sphere[i].vplIndices.begin(), sphere[i].vplIndices.end());
            for (std::uint32_t v : tight[i].vplIndices)
                EXPECT_TRUE(big.count(v)) << "tight-sphere list not in sphere list";
            ellipsoidSmaller += ellipsoid[i].vplIndices.size() < tight[i].vplIndices.size() ? 1 : 0;
        }
    }
    std::printf(
        "%d list decisions compared, %d borderline skipped, %d contributing VPL-list pairs, %d lists where "
        "the ellipsoid is tighter, %d glossy ones culled by the tangent plane alone, %d diffuse ones by the box test alone\n",
        compared, borderline, contributing, ellipsoidSmaller, behind, outOfReach);
    EXPECT_LT(borderline, compared / 100 + 1);
    return n;
}

TEST_F(TiledListGLTest, ListsMatchCpuTestsAndHoldEveryContributingVpl) {
    const ListCounts n = compareListsWithCpuTests(2, 2);
    EXPECT_GT(n.behind, 0);
    EXPECT_GT(n.outOfReach, 0);
    EXPECT_GT(n.compared, 1000);
    EXPECT_GT(n.contributing, 50);
    EXPECT_GT(n.ellipsoidSmaller, 0);
}

// Glossy groups (K = 4, K_g = 2): a glossy list is culled once for its group, over the receivers of its four
// member classes, and each member's pixels walk it; it holds what the CPU's tests over all their pixels keep.
TEST_F(TiledListGLTest, AGlossyGroupsListsMatchCpuTestsOverEveryMembersPixels) {
    const ListCounts n = compareListsWithCpuTests(4, 2);
    EXPECT_GT(n.groupCompared, 1000);
    EXPECT_GT(n.contributing, 50);
}

// Root-mean-square difference over the pixels with geometry.
double rmse(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c) sum += (a[i][c] - b[i][c]) * (a[i][c] - b[i][c]);
    return std::sqrt(sum / double(a.size() * 3));
}

TEST_F(TiledListGLTest, FilterBringsInterleavedImageCloserToReference) {
    lookDownZ();
    makeGbuffer(64, [&](int, int) { return windowDepthOf(4.0f); });
    // Many weak diffuse VPLs well above the wall: smooth indirect light.
    makeRsm(32, randomVpls(32 * 32, 4, 1.5f, false));
    slc::Settings s;
    s.method = slc::Method::Reference;
    s.vplSites = 1024;
    s.interleave = 1;
    s.filter = false;
    mSlc->render(inputs({0, 0, 1}), s, mOut.id());
    const auto reference = readOut();
    s.interleave = 8;
    s.method = slc::Method::Tiled;
    mSlc->render(inputs({0, 0, 1}), s, mOut.id());
    const auto unfiltered = readOut();
    s.filter = true;
    mSlc->render(inputs({0, 0, 1}), s, mOut.id());
    const auto filtered = readOut();
    const double before = rmse(unfiltered, reference), after = rmse(filtered, reference);
    std::printf("RMSE against the K = 1 reference: unfiltered %.4g, filtered %.4g\n", before, after);
    EXPECT_LT(after, 0.5 * before);
}

EdgeBleed TiledListGLTest::filterBleed(int first) {
    makeRsm(16, randomVpls(16 * 16, 6, 2.5f, false));
    slc::Settings s;
    s.method = slc::Method::Reference;
    s.vplSites = 256;
    s.interleave = 1;
    s.filter = false;
    mSlc->render(inputs({0, 0, 1}), s, mOut.id());
    const auto sharp = readOut();
    s.filter = true;
    mSlc->render(inputs({0, 0, 1}), s, mOut.id());
    const auto filtered = readOut();
    EdgeBleed out;
    for (int y = 8; y < 56; ++y) {
        const std::size_t left = std::size_t(y * 64 + 31), right = std::size_t(y * 64 + 32);
        out.contrast = std::max(out.contrast, double(sharp[left].x / sharp[right].x));
        for (int x = first; x < first + 4; ++x) {
            const std::size_t i = std::size_t(y * 64 + x);
            out.worst = std::max(out.worst, std::abs(double(filtered[i].x) / sharp[i].x - 1.0));
        }
    }
    return out;
}

// The filter's normal weight is what keeps a crease apart where both sides lie at one depth (the plane weight
// sees no step there for the side facing the camera): with it removed the whole GL suite passed. Left half
// facing the camera, right half turned 60 degrees about y, one depth: the left columns by the crease keep
// their unfiltered E.
TEST_F(TiledListGLTest, FilterDoesNotBleedAcrossACreaseAtOneDepth) {
    lookDownZ();
    const glm::vec3 turned = glm::normalize(glm::vec3(std::sin(1.047f), 0.0f, std::cos(1.047f)));
    makeGbuffer(
        64, [&](int, int) { return windowDepthOf(4.0f); },
        [&](int x, int) { return x < 32 ? glm::vec3(0.0f, 0.0f, 1.0f) : turned; });
    const EdgeBleed bleed = filterBleed(28);  // the left columns by the crease
    const double contrast = bleed.contrast, worst = bleed.worst;
    std::printf("left/right contrast at the crease %.2f, largest relative change on the left %.4f\n", contrast, worst);
    ASSERT_GT(contrast, 1.5) << "the test needs a strong crease";
    // The same bound as the depth edge's: what the filter moves a smooth region by is below it.
    EXPECT_LT(worst, 0.05);
}

TEST_F(TiledListGLTest, FilterDoesNotBleedAcrossADepthEdge) {
    lookDownZ();
    // Near plane (d = 2) on the left, far plane (d = 8) on the right: the near one is much brighter.
    makeGbuffer(64, [&](int x, int) { return windowDepthOf(x < 32 ? 2.0f : 8.0f); });
    // Compare the columns next to the edge on the far (dark) side.
    const EdgeBleed bleed = filterBleed(32);
    const double contrast = bleed.contrast, worst = bleed.worst;
    std::printf("near/far contrast at the edge %.2f, largest relative change on the far side %.4f\n", contrast, worst);
    ASSERT_GT(contrast, 3.0) << "the test needs a strong edge";
    EXPECT_LT(worst, 0.05);
}

}  // namespace
