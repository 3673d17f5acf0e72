// Visibility's BVH and its exact tests on the CPU (bvh.h, glsl/common/slc_visibility.glsl): the build's
// invariants, its any-hit walk against brute force over every triangle, both against an independent
// double-precision ray caster away from edges, the ray convention (a flat floor never shadows itself), and
// the watertight test on a closed surface.
#include "bvh.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <random>

namespace {

using slc::detail::buildBvh;
using slc::detail::Bvh;
using slc::detail::bvhOccluded;
using slc::detail::BvhTriangle;
namespace shared = slc::shared;

std::vector<BvhTriangle> randomSoup(std::mt19937& rng, int count, float extent, float size) {
    std::uniform_real_distribution<float> where(-extent, extent), offset(-size, size);
    std::vector<BvhTriangle> out;
    for (int i = 0; i < count; ++i) {
        const glm::vec3 c(where(rng), where(rng), where(rng));
        BvhTriangle t;
        t.a = c + glm::vec3(offset(rng), offset(rng), offset(rng));
        t.b = c + glm::vec3(offset(rng), offset(rng), offset(rng));
        t.c = c + glm::vec3(offset(rng), offset(rng), offset(rng));
        t.primitive = std::uint32_t(i);
        out.push_back(t);
    }
    return out;
}

shared::SlcShadowRay segment(const glm::vec3& from, const glm::vec3& to) {
    shared::SlcShadowRay ray;
    ray.origin = from;
    ray.direction = to - from;
    ray.tMax = 1.0f;
    return ray;
}

bool bruteForce(const std::vector<BvhTriangle>& triangles, const shared::SlcShadowRay& ray) {
    const shared::SlcWatertightRay w = shared::slcWatertightRay(ray);
    for (const BvhTriangle& t : triangles)
        if (shared::slcRayHitsTriangle(w, t.a, t.b, t.c).hit) return true;
    return false;
}

// An independent test: Möller–Trumbore in double. Returns the hit's smallest margin to the triangle's
// edges and to the segment's ends (negative: a miss), so that callers can skip the rays that graze an edge.
double independentMargin(const BvhTriangle& t, const shared::SlcShadowRay& ray) {
    const glm::dvec3 o(ray.origin), d(ray.direction), a(t.a), e1 = glm::dvec3(t.b) - a, e2 = glm::dvec3(t.c) - a;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-300) return -1.0;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det, tt = glm::dot(e2, q) / det;
    return std::min({u, v, 1.0 - u - v, tt, double(ray.tMax) - tt});
}

TEST(BvhTest, EveryTriangleIsInOneLeafAndEveryBoxHoldsItsChildren) {
    std::mt19937 rng(7);
    const std::vector<BvhTriangle> soup = randomSoup(rng, 5000, 10.0f, 0.5f);
    const Bvh bvh = buildBvh(soup);
    ASSERT_EQ(bvh.triangleCount(), soup.size());
    std::vector<int> seen(soup.size(), 0);
    std::vector<std::pair<std::uint32_t, int>> stack{{0u, 0}};
    while (!stack.empty()) {
        const auto [node, depth] = stack.back();
        stack.pop_back();
        ASSERT_LT(depth, shared::SLC_BVH_MAX_DEPTH);
        const glm::vec4 lo = bvh.nodes[2 * node], hi = bvh.nodes[2 * node + 1];
        const std::uint32_t first = glm::floatBitsToUint(lo.w), count = glm::floatBitsToUint(hi.w);
        auto inside = [&](const glm::vec3& p) {
            return glm::all(glm::lessThanEqual(glm::vec3(lo), p)) && glm::all(glm::lessThanEqual(p, glm::vec3(hi)));
        };
        if (count == 0) {
            for (std::uint32_t child : {first, first + 1}) {
                EXPECT_TRUE(inside(glm::vec3(bvh.nodes[2 * child])) && inside(glm::vec3(bvh.nodes[2 * child + 1])));
                stack.push_back({child, depth + 1});
            }
            continue;
        }
        EXPECT_LE(count, std::uint32_t(shared::SLC_BVH_LEAF_TRIANGLES));
        for (std::uint32_t i = first; i < first + count; ++i) {
            for (int v = 0; v < 3; ++v) EXPECT_TRUE(inside(glm::vec3(bvh.triangles[3 * i + std::uint32_t(v)])));
            ++seen[glm::floatBitsToUint(bvh.triangles[3 * i].w)];
        }
    }
    for (std::size_t i = 0; i < seen.size(); ++i) EXPECT_EQ(seen[i], 1) << "triangle " << i;
}

TEST(BvhTest, CoincidentTrianglesStayWithinTheStackDepth) {
    // 100,000 copies of one triangle: no plane separates their centroids, so the build halves by count.
    std::vector<BvhTriangle> same(100000, BvhTriangle{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0});
    const Bvh bvh = buildBvh(same);
    EXPECT_LT(bvh.depth, shared::SLC_BVH_MAX_DEPTH);
    EXPECT_EQ(bvh.triangleCount(), same.size());
    EXPECT_TRUE(bvhOccluded(bvh, segment({0.2f, 0.2f, 1.0f}, {0.2f, 0.2f, -1.0f})));
    EXPECT_FALSE(bvhOccluded(bvh, segment({0.8f, 0.8f, 1.0f}, {0.8f, 0.8f, -1.0f})));
}

TEST(BvhTest, TheWalkAgreesWithBruteForceAndAnIndependentCasterOnRandomRays) {
    std::mt19937 rng(11);
    const std::vector<BvhTriangle> soup = randomSoup(rng, 3000, 5.0f, 0.6f);
    const Bvh bvh = buildBvh(soup);
    std::uniform_real_distribution<float> where(-6.0f, 6.0f);
    int hits = 0, compared = 0;
    for (int i = 0; i < 5000; ++i) {
        const shared::SlcShadowRay ray =
            segment({where(rng), where(rng), where(rng)}, {where(rng), where(rng), where(rng)});
        const bool walked = bvhOccluded(bvh, ray);
        // The walk and brute force run the same triangle test: they agree on every ray, edges included.
        ASSERT_EQ(walked, bruteForce(soup, ray)) << "ray " << i;
        // The independent caster agrees wherever no hit lies within 1e-4 of an edge or an end (float
        // rounding of the shear is about 1e-6 of the coordinates here).
        double closest = -1.0;
        bool grazes = false;
        for (const BvhTriangle& t : soup) {
            const double m = independentMargin(t, ray);
            if (std::abs(m) < 1e-4) grazes = true;
            closest = std::max(closest, m);
        }
        if (grazes) continue;
        ++compared;
        hits += walked ? 1 : 0;
        ASSERT_EQ(walked, closest > 0.0) << "ray " << i;
    }
    EXPECT_GT(compared, 4750);
    EXPECT_GT(hits, 500);  // the soup blocks a good share of the rays: both answers are exercised
    EXPECT_LT(hits, compared - 500);
}

TEST(BvhTest, AFlatFloorNeverShadowsItselfAndAWallBetweenBlocks) {
    // A floor of 2 × 2 m in 20 × 20 quads and, across it, a wall at x = 0 that stops 1 m up.
    std::vector<BvhTriangle> floor;
    const int n = 20;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const float x0 = -1.0f + 2.0f * float(i) / n, x1 = -1.0f + 2.0f * float(i + 1) / n;
            const float z0 = -1.0f + 2.0f * float(j) / n, z1 = -1.0f + 2.0f * float(j + 1) / n;
            floor.push_back({{x0, 0, z0}, {x1, 0, z0}, {x1, 0, z1}, 0});
            floor.push_back({{x0, 0, z0}, {x1, 0, z1}, {x0, 0, z1}, 0});
        }
    Bvh bvh = buildBvh(floor);
    const float epsilon = shared::SLC_VISIBILITY_DEFAULT_EPSILON * glm::length(bvh.hi - bvh.lo);
    const glm::vec3 up(0, 1, 0);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> where(-1.0f, 1.0f);
    for (int i = 0; i < 5000; ++i) {
        const glm::vec3 x(where(rng), 0.0f, where(rng)), xv(where(rng), 0.0f, where(rng));
        ASSERT_FALSE(bvhOccluded(bvh, shared::slcShadowRay(x, up, xv, up, epsilon))) << "ray " << i;
    }
    std::vector<BvhTriangle> withWall = floor;
    withWall.push_back({{0, 0, -1}, {0, 1, -1}, {0, 1, 1}, 1});
    withWall.push_back({{0, 0, -1}, {0, 1, 1}, {0, 0, 1}, 1});
    bvh = buildBvh(withWall);
    EXPECT_TRUE(bvhOccluded(bvh, shared::slcShadowRay({-0.5f, 0, 0}, up, {0.5f, 0, 0.3f}, up, epsilon)));
    EXPECT_FALSE(bvhOccluded(bvh, shared::slcShadowRay({-0.5f, 0, 0}, up, {-0.9f, 0, 0.3f}, up, epsilon)));
    // Over the wall's top: a ray from 1.5 m on one side to 1.5 m on the other passes.
    EXPECT_FALSE(bvhOccluded(bvh, segment({-0.5f, 1.5f, 0}, {0.5f, 1.5f, 0})));
}

TEST(BvhTest, RaysThroughTheEdgesAndVerticesOfAClosedBoxAlwaysHitIt) {
    // A cube of 12 triangles; rays from its centre straight through its edges' and corners' points must hit
    // (watertight), however they are permuted and sheared.
    std::vector<BvhTriangle> box;
    const glm::vec3 c[8] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                            {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    const int faces[6][4] = {{0, 1, 2, 3}, {4, 7, 6, 5}, {0, 4, 5, 1}, {3, 2, 6, 7}, {0, 3, 7, 4}, {1, 5, 6, 2}};
    for (const auto& f : faces) {
        box.push_back({c[f[0]], c[f[1]], c[f[2]], 0});
        box.push_back({c[f[0]], c[f[2]], c[f[3]], 0});
    }
    const Bvh bvh = buildBvh(box);
    int rays = 0;
    for (int i = -4; i <= 4; ++i)
        for (int j = -4; j <= 4; ++j)
            for (const glm::vec3 target :
                 {glm::vec3(float(i) / 4, float(j) / 4, 1), glm::vec3(float(i) / 4, 1, float(j) / 4),
                  glm::vec3(1, float(i) / 4, float(j) / 4), glm::vec3(float(i) / 4, float(i) / 4, 1)}) {
                ++rays;
                EXPECT_TRUE(bvhOccluded(bvh, segment(glm::vec3(0.0f), 3.0f * target))) << target.x << " " << target.y;
            }
    EXPECT_EQ(rays, 324);
}

}  // namespace
