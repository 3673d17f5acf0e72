// Names of the public enums, the timing clock's choice, and the CPU helpers of interleaving (the module's choices, for hosts and tests).
#include <slc/shared.h>
#include <slc/slc.h>

#include <algorithm>
#include <cctype>
#include <cmath>

namespace slc {

static_assert(int(LightType::Spot) == shared::SLC_LIGHT_SPOT && int(LightType::Directional) == shared::SLC_LIGHT_DIRECTIONAL &&
                  int(LightType::Point) == shared::SLC_LIGHT_POINT,
              "LightType values are the shader's SLC_LIGHT_*");

bool includesDiffuse(VplKinds kinds) { return kinds == VplKinds::All || kinds == VplKinds::Diffuse; }
bool includesGlossy(VplKinds kinds) { return kinds == VplKinds::All || kinds == VplKinds::Glossy; }

const char* toString(Method method) {
    switch (method) {
    case Method::Tiled: return "tiled";
    case Method::NoCull: return "nocull";
    case Method::Reference: return "reference";
    case Method::Splat: return "splat";
    case Method::Clustered: return "clustered";
    }
    return "?";
}
const char* toString(Bound bound) {
    switch (bound) {
    case Bound::Ellipsoid: return "ellipsoid";
    case Bound::Sphere: return "sphere";
    case Bound::TightSphere: return "tight-sphere";
    }
    return "?";
}
const char* toString(VplKinds kinds) {
    switch (kinds) {
    case VplKinds::All: return "all";
    case VplKinds::Diffuse: return "diffuse";
    case VplKinds::Glossy: return "glossy";
    }
    return "?";
}
const char* toString(Conservative conservative) {
    switch (conservative) {
    case Conservative::Auto: return "auto";
    case Conservative::Hardware: return "hw";
    case Conservative::GeometryShader: return "gs";
    }
    return "?";
}
const char* toString(LightType type) {
    switch (type) {
    case LightType::Spot: return "spot";
    case LightType::Directional: return "directional";
    case LightType::Point: return "point";
    }
    return "?";
}
const char* toString(TimingClock clock) {
    switch (clock) {
    case TimingClock::Auto: return "auto";
    case TimingClock::Finish: return "finish";
    case TimingClock::Query: return "query";
    }
    return "?";
}

bool isSoftwareRenderer(const std::string& glRenderer) {
    std::string lower = glRenderer;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    for (const char* name : {"llvmpipe", "softpipe", "swrast", "swiftshader", "software"})
        if (lower.find(name) != std::string::npos) return true;
    return false;
}

TimingClock resolveTimingClock(TimingClock requested, const std::string& glRenderer) {
    if (requested != TimingClock::Auto) return requested;
    return isSoftwareRenderer(glRenderer) ? TimingClock::Finish : TimingClock::Query;
}

template <> const std::vector<Method>& allValues<Method>() {
    static const std::vector<Method> values = {Method::Tiled, Method::NoCull, Method::Reference, Method::Splat,
                                               Method::Clustered};
    return values;
}
template <> const std::vector<Bound>& allValues<Bound>() {
    static const std::vector<Bound> values = {Bound::Ellipsoid, Bound::Sphere, Bound::TightSphere};
    return values;
}
template <> const std::vector<VplKinds>& allValues<VplKinds>() {
    static const std::vector<VplKinds> values = {VplKinds::All, VplKinds::Diffuse, VplKinds::Glossy};
    return values;
}
template <> const std::vector<Conservative>& allValues<Conservative>() {
    static const std::vector<Conservative> values = {Conservative::Auto, Conservative::Hardware,
                                                     Conservative::GeometryShader};
    return values;
}
template <> const std::vector<LightType>& allValues<LightType>() {
    static const std::vector<LightType> values = {LightType::Spot, LightType::Directional, LightType::Point};
    return values;
}
template <> const std::vector<TimingClock>& allValues<TimingClock>() {
    static const std::vector<TimingClock> values = {TimingClock::Auto, TimingClock::Finish, TimingClock::Query};
    return values;
}

namespace {
template <class Enum> bool parseEnum(const std::string& text, Enum& out) {
    for (Enum value : allValues<Enum>())
        if (text == toString(value)) {
            out = value;
            return true;
        }
    return false;
}
}  // namespace

bool parse(const std::string& text, Method& out) { return parseEnum(text, out); }
bool parse(const std::string& text, Bound& out) { return parseEnum(text, out); }
bool parse(const std::string& text, VplKinds& out) { return parseEnum(text, out); }
bool parse(const std::string& text, Conservative& out) { return parseEnum(text, out); }
bool parse(const std::string& text, LightType& out) { return parseEnum(text, out); }
bool parse(const std::string& text, TimingClock& out) { return parseEnum(text, out); }

std::vector<ClassSlots> classSlots(int sites, int interleave) {
    const int classes = interleave * interleave;
    std::vector<ClassSlots> out(static_cast<std::size_t>(classes));
    const int q = sites / classes, rem = sites % classes;
    std::uint32_t first = 0;
    for (int k = 0; k < classes; ++k) {
        out[std::size_t(k)].first = first;
        out[std::size_t(k)].count = std::uint32_t(q + (k < rem ? 1 : 0));
        out[std::size_t(k)].fluxScale = float(sites) / float(out[std::size_t(k)].count);
        first += out[std::size_t(k)].count;
    }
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

std::vector<std::uint32_t> slotSites(int sites, int interleave, std::uint32_t vplSeed) {
    std::vector<std::uint32_t> order = shuffleSites(sites, vplSeed);
    const glm::ivec2 grid = siteGrid(std::max(sites, 1));
    for (const ClassSlots& c : classSlots(sites, interleave)) {
        auto begin = order.begin() + std::ptrdiff_t(c.first), end = begin + std::ptrdiff_t(c.count);
        std::sort(begin, end, [&](std::uint32_t a, std::uint32_t b) {
            return siteMortonKey(a, grid) < siteMortonKey(b, grid);
        });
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

}  // namespace slc
