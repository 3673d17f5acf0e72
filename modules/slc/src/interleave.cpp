// The CPU side of interleaved sampling, the module's choices for hosts and tests: how the sites split into
// K² classes (classSlots) and K_g² glossy groups (glossyGroupSlots), the fixed shuffle and the order of a class's sites (slotSites), the sites' grid
// over the RSM (siteGrid) and a pixel's class (pixelClass, the shaders' slcPixelClass).
#include <slc/shared.h>
#include <slc/slc.h>

#include <algorithm>
#include <cmath>

namespace slc {

std::vector<ClassSlots> classSlots(int sites, int interleave, int glossyInterleave) {
    const int classes = interleave * interleave;
    const int kg = glossyInterleave == 0 ? interleave : glossyInterleave;
    std::vector<ClassSlots> out(static_cast<std::size_t>(classes));
    const int q = sites / classes, rem = sites % classes;
    // Counts and runs by slot position (slcClassAtPosition): a glossy group's members are one run.
    std::uint32_t first = 0;
    for (int p = 0; p < classes; ++p) {
        ClassSlots& c = out[std::size_t(shared::slcClassAtPosition(p, interleave, kg))];
        c.first = first;
        c.count = std::uint32_t(q + (p < rem ? 1 : 0));
        c.fluxScale = float(sites) / float(c.count);
        first += c.count;
    }
    return out;
}

std::vector<ClassSlots> glossyGroupSlots(int sites, int interleave, int glossyInterleave) {
    const int kg = glossyInterleave == 0 ? interleave : glossyInterleave;
    const std::vector<ClassSlots> classes = classSlots(sites, interleave, kg);
    std::vector<ClassSlots> out(std::size_t(kg * kg));
    std::vector<bool> seen(out.size(), false);
    for (int k = 0; k < interleave * interleave; ++k) {
        const std::size_t g = std::size_t(shared::slcGlossyGroup(k, interleave, kg));
        const ClassSlots& c = classes[std::size_t(k)];
        if (!seen[g]) out[g] = {c.first, 0u, 1.0f}, seen[g] = true;
        out[g].first = std::min(out[g].first, c.first);
        out[g].count += c.count;
    }
    for (ClassSlots& g : out) g.fluxScale = float(sites) / float(g.count);
    return out;
}

std::vector<std::uint32_t> shuffleSites(int sites, std::uint32_t vplSeed) {
    std::vector<std::uint32_t> order(std::size_t(std::max(sites, 0)));
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = std::uint32_t(i);
    for (std::size_t i = order.size(); i > 1; --i) {
        const std::uint32_t j = shared::slcHash2(vplSeed ^ 0x5bd1e995u, std::uint32_t(i)) % std::uint32_t(i);
        std::swap(order[i - 1], order[j]);
    }
    return order;
}

std::uint64_t siteMortonKey(std::uint32_t site, glm::ivec2 grid) {
    auto spread = [](std::uint64_t v) {  // the 32 bits of v to the even bits
        v = (v | (v << 16)) & 0x0000ffff0000ffffull;
        v = (v | (v << 8)) & 0x00ff00ff00ff00ffull;
        v = (v | (v << 4)) & 0x0f0f0f0f0f0f0f0full;
        v = (v | (v << 2)) & 0x3333333333333333ull;
        return (v | (v << 1)) & 0x5555555555555555ull;
    };
    const std::uint32_t x = site % std::uint32_t(grid.x), y = site / std::uint32_t(grid.x);
    return spread(x) | (spread(y) << 1);
}

std::vector<std::uint32_t> slotSites(int sites, int interleave, std::uint32_t vplSeed, int glossyInterleave) {
    std::vector<std::uint32_t> order = shuffleSites(sites, vplSeed);
    const glm::ivec2 grid = siteGrid(std::max(sites, 1));
    // Each site's key once (temporal accumulation reshuffles every frame); keys are distinct, so the
    // order is the one any sort gives.
    std::vector<std::uint64_t> key(order.size());
    for (std::size_t site = 0; site < key.size(); ++site) key[site] = siteMortonKey(std::uint32_t(site), grid);
    for (const ClassSlots& c : classSlots(sites, interleave, glossyInterleave)) {
        auto begin = order.begin() + std::ptrdiff_t(c.first), end = begin + std::ptrdiff_t(c.count);
        std::sort(begin, end, [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    }
    return order;
}

glm::ivec2 siteGrid(int sites) {
    int gridX = int(std::sqrt(double(sites)));
    while (gridX > 1 && sites % gridX != 0) --gridX;
    gridX = std::max(gridX, 1);
    return {gridX, sites / gridX};
}

int pixelClass(int x, int y, int interleave) { return shared::slcPixelClass(glm::ivec2(x, y), interleave); }

int glossyGroup(int pixelClass, int interleave, int glossyInterleave) {
    return shared::slcGlossyGroup(pixelClass, interleave, glossyInterleave == 0 ? interleave : glossyInterleave);
}

}  // namespace slc
