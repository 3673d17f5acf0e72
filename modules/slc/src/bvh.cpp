#include "bvh.h"

#include <algorithm>
#include <array>
#include <limits>

namespace slc::detail {

namespace {

constexpr int kBins = 16;  // SAH bins along a node's longest centroid axis

struct Box {
    glm::vec3 lo{std::numeric_limits<float>::max()}, hi{-std::numeric_limits<float>::max()};
    void add(const glm::vec3& p) {
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    void add(const Box& b) {
        lo = glm::min(lo, b.lo);
        hi = glm::max(hi, b.hi);
    }
    bool empty() const { return lo.x > hi.x; }
    // Half the surface area (the SAH's ratios need no factor), in double: a scene's extent squared may
    // pass float's range.
    double area() const {
        if (empty()) return 0.0;
        const glm::dvec3 d = glm::dvec3(hi) - glm::dvec3(lo);
        return d.x * d.y + d.y * d.z + d.z * d.x;
    }
};

struct Item {
    Box box;
    glm::vec3 centroid;
    std::uint32_t triangle;
};

class Builder {
public:
    explicit Builder(std::vector<BvhTriangle>& triangles) : mTriangles(triangles) {
        mItems.reserve(triangles.size());
        for (std::uint32_t i = 0; i < std::uint32_t(triangles.size()); ++i) {
            Item item;
            item.box.add(triangles[i].a);
            item.box.add(triangles[i].b);
            item.box.add(triangles[i].c);
            item.centroid = (triangles[i].a + triangles[i].b + triangles[i].c) / 3.0f;
            item.triangle = i;
            mItems.push_back(item);
        }
    }

    Bvh build() {
        Bvh bvh;
        if (mItems.empty()) return bvh;
        mNodes.reserve(2 * mItems.size() / std::size_t(shared::SLC_BVH_LEAF_TRIANGLES) + 2);
        mNodes.emplace_back();
        split(0, 0, mItems.size(), 0);
        bvh.depth = mDepth;
        bvh.lo = mNodes[0].box.lo;
        bvh.hi = mNodes[0].box.hi;
        bvh.nodes.reserve(mNodes.size() * std::size_t(shared::SLC_BVH_NODE_TEXELS));
        for (const Node& n : mNodes) {
            bvh.nodes.emplace_back(n.box.lo, glm::uintBitsToFloat(n.first));
            bvh.nodes.emplace_back(n.box.hi, glm::uintBitsToFloat(n.count));
        }
        bvh.triangles.reserve(mItems.size() * std::size_t(shared::SLC_BVH_TRIANGLE_TEXELS));
        for (const Item& item : mItems) {
            const BvhTriangle& t = mTriangles[item.triangle];
            bvh.triangles.emplace_back(t.a, glm::uintBitsToFloat(t.primitive));
            bvh.triangles.emplace_back(t.b, t.asksHook ? 1.0f : 0.0f);
            bvh.triangles.emplace_back(t.c, 0.0f);
        }
        return bvh;
    }

private:
    struct Node {
        Box box;
        std::uint32_t first = 0, count = 0;
    };

    // Makes node `index` over items [begin, end): a leaf, or an inner node whose two children follow.
    void split(std::size_t index, std::size_t begin, std::size_t end, int depth) {
        Box box, centroids;
        for (std::size_t i = begin; i < end; ++i) {
            box.add(mItems[i].box);
            centroids.add(mItems[i].centroid);
        }
        mNodes[index].box = box;
        mDepth = std::max(mDepth, depth);
        const std::size_t count = end - begin;
        if (count <= std::size_t(shared::SLC_BVH_LEAF_TRIANGLES)) {
            mNodes[index].first = std::uint32_t(begin);
            mNodes[index].count = std::uint32_t(count);
            return;
        }
        const glm::vec3 extent = centroids.hi - centroids.lo;
        const int axis = extent.x >= extent.y ? (extent.x >= extent.z ? 0 : 2) : (extent.y >= extent.z ? 1 : 2);
        std::size_t middle = 0;
        if (depth < kBvhSahDepth && extent[axis] > 0.0f) middle = sahSplit(begin, end, axis, centroids);
        if (middle <= begin || middle >= end) {
            // Halve by count along the axis: what keeps the depth bounded for any input (coincident
            // centroids included, where no plane separates anything).
            middle = begin + count / 2;
            std::nth_element(mItems.begin() + std::ptrdiff_t(begin), mItems.begin() + std::ptrdiff_t(middle),
                             mItems.begin() + std::ptrdiff_t(end),
                             [axis](const Item& p, const Item& q) { return p.centroid[axis] < q.centroid[axis]; });
        }
        const std::size_t left = mNodes.size();
        mNodes[index].first = std::uint32_t(left);
        mNodes[index].count = 0;
        mNodes.emplace_back();
        mNodes.emplace_back();
        split(left, begin, middle, depth + 1);
        split(left + 1, middle, end, depth + 1);
    }

    // The binned SAH's best plane along `axis`; returns where the items were partitioned (begin or end
    // when no plane separates them).
    std::size_t sahSplit(std::size_t begin, std::size_t end, int axis, const Box& centroids) {
        std::array<Box, kBins> bins;
        std::array<std::size_t, kBins> counts{};
        const float lo = centroids.lo[axis];
        const float scale = float(kBins) / (centroids.hi[axis] - lo);
        auto binOf = [&](const Item& item) {
            const int b = int((item.centroid[axis] - lo) * scale);
            return std::min(std::max(b, 0), kBins - 1);
        };
        for (std::size_t i = begin; i < end; ++i) {
            const int b = binOf(mItems[i]);
            bins[std::size_t(b)].add(mItems[i].box);
            ++counts[std::size_t(b)];
        }
        // Cost of a plane after bin p: area(left) · n(left) + area(right) · n(right).
        std::array<double, kBins> leftCost{};
        Box running;
        std::size_t n = 0;
        for (int p = 0; p < kBins - 1; ++p) {
            running.add(bins[std::size_t(p)]);
            n += counts[std::size_t(p)];
            leftCost[std::size_t(p)] = running.area() * double(n);
        }
        running = Box();
        n = 0;
        double best = std::numeric_limits<double>::infinity();
        int bestPlane = -1;
        for (int p = kBins - 1; p > 0; --p) {
            running.add(bins[std::size_t(p)]);
            n += counts[std::size_t(p)];
            const double cost = leftCost[std::size_t(p - 1)] + running.area() * double(n);
            if (n < end - begin && n > 0 && cost < best) {
                best = cost;
                bestPlane = p - 1;
            }
        }
        if (bestPlane < 0) return begin;
        auto middle = std::partition(mItems.begin() + std::ptrdiff_t(begin), mItems.begin() + std::ptrdiff_t(end),
                                     [&](const Item& item) { return binOf(item) <= bestPlane; });
        return std::size_t(middle - mItems.begin());
    }

    std::vector<BvhTriangle>& mTriangles;
    std::vector<Item> mItems;
    std::vector<Node> mNodes;
    int mDepth = 0;
};

}  // namespace

Bvh buildBvh(std::vector<BvhTriangle> triangles) { return Builder(triangles).build(); }

bool bvhOccluded(const Bvh& bvh, const shared::SlcShadowRay& ray) {
    if (bvh.nodes.empty() || !(ray.tMax > 0.0f)) return false;
    const shared::SlcWatertightRay w = shared::slcWatertightRay(ray);
    const glm::vec3 inverse = shared::slcRayInverse(ray.direction);
    std::uint32_t stack[shared::SLC_BVH_MAX_DEPTH];
    int depth = 0;
    std::uint32_t node = 0;
    for (;;) {
        const glm::vec4& lo = bvh.nodes[std::size_t(node) * shared::SLC_BVH_NODE_TEXELS];
        const glm::vec4& hi = bvh.nodes[std::size_t(node) * shared::SLC_BVH_NODE_TEXELS + 1];
        if (shared::slcRayHitsBox(ray.origin, inverse, ray.tMax, glm::vec3(lo), glm::vec3(hi))) {
            const std::uint32_t first = glm::floatBitsToUint(lo.w), count = glm::floatBitsToUint(hi.w);
            if (count == 0) {
                stack[depth++] = first + 1;
                node = first;
                continue;
            }
            for (std::uint32_t i = first; i < first + count; ++i) {
                const std::size_t t = std::size_t(i) * shared::SLC_BVH_TRIANGLE_TEXELS;
                if (shared::slcRayHitsTriangle(w, glm::vec3(bvh.triangles[t]), glm::vec3(bvh.triangles[t + 1]),
                                               glm::vec3(bvh.triangles[t + 2]))
                        .hit)
                    return true;
            }
        }
        if (depth == 0) return false;
        node = stack[--depth];
    }
}

}  // namespace slc::detail
