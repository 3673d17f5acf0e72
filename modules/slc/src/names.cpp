// Names of the public enums (one table each), the methods' traits and the timing clock's choice.
#include <slc/shared.h>
#include <slc/slc.h>

#include <algorithm>
#include <cctype>

namespace slc {

static_assert(int(LightType::Spot) == shared::SLC_LIGHT_SPOT &&
                  int(LightType::Directional) == shared::SLC_LIGHT_DIRECTIONAL &&
                  int(LightType::Point) == shared::SLC_LIGHT_POINT,
              "LightType values are the shader's SLC_LIGHT_*");

bool includesDiffuse(VplKinds kinds) { return kinds == VplKinds::All || kinds == VplKinds::Diffuse; }
bool includesGlossy(VplKinds kinds) { return kinds == VplKinds::All || kinds == VplKinds::Glossy; }

namespace {

// One {value, name} row per enumerator, in declaration order: toString, parse and allValues read only
// these tables, so an enumerator is one row here. A method's row also holds its traits.
template <class Enum> struct Named {
    Enum value;
    const char* name;
};
struct MethodRow {
    Method value;
    const char* name;
    MethodTraits traits;  // roulette, culls, raster
};
constexpr MethodRow kMethods[] = {{Method::Tiled, "tiled", {true, true, false}},
                                  {Method::NoCull, "nocull", {true, false, false}},
                                  {Method::Reference, "reference", {false, false, false}},
                                  {Method::Splat, "splat", {true, true, true}},
                                  {Method::Clustered, "clustered", {true, true, true}}};
constexpr Named<Bound> kBounds[] = {
    {Bound::Ellipsoid, "ellipsoid"}, {Bound::Sphere, "sphere"}, {Bound::TightSphere, "tight-sphere"}};
constexpr Named<VplKinds> kVplKinds[] = {
    {VplKinds::All, "all"}, {VplKinds::Diffuse, "diffuse"}, {VplKinds::Glossy, "glossy"}};
constexpr Named<Conservative> kConservatives[] = {
    {Conservative::Auto, "auto"}, {Conservative::Hardware, "hw"}, {Conservative::GeometryShader, "gs"}};
constexpr Named<LightType> kLightTypes[] = {
    {LightType::Spot, "spot"}, {LightType::Directional, "directional"}, {LightType::Point, "point"}};
constexpr Named<TimingClock> kTimingClocks[] = {
    {TimingClock::Auto, "auto"}, {TimingClock::Finish, "finish"}, {TimingClock::Query, "query"}};
constexpr Named<Temporal> kTemporals[] = {{Temporal::Off, "off"}, {Temporal::Accumulate, "accumulate"}};
constexpr Named<GlossyVpls> kGlossyVpls[] = {{GlossyVpls::Patch, "patch"}, {GlossyVpls::Point, "point"}};
constexpr Named<SiteSampling> kSiteSampling[] = {{SiteSampling::Strata, "strata"},
                                                 {SiteSampling::Importance, "importance"}};
constexpr Named<Visibility> kVisibilities[] = {
    {Visibility::Off, "off"}, {Visibility::Exact, "exact"}, {Visibility::Rays, "rays"}};
constexpr Named<FilterEdge> kFilterEdges[] = {{FilterEdge::Plane, "plane"}, {FilterEdge::Depth, "depth"}};
constexpr Named<TemporalChange> kTemporalChanges[] = {{TemporalChange::Gradient, "gradient"},
                                                      {TemporalChange::Reset, "reset"}};

template <class Row, std::size_t N, class Enum> const char* nameIn(const Row (&table)[N], Enum value) {
    for (const Row& row : table)
        if (row.value == value) return row.name;
    return "?";
}
template <class Row, std::size_t N, class Enum>
bool parseIn(const Row (&table)[N], const std::string& text, Enum& out) {
    for (const Row& row : table)
        if (text == row.name) {
            out = row.value;
            return true;
        }
    return false;
}
template <class Row, std::size_t N> auto valuesIn(const Row (&table)[N]) {
    std::vector<decltype(table[0].value)> out;
    for (const Row& row : table) out.push_back(row.value);
    return out;
}

}  // namespace

static_assert(int(Bound::Ellipsoid) == shared::SLC_BOUND_ELLIPSOID && int(Bound::Sphere) == shared::SLC_BOUND_SPHERE &&
                  int(Bound::TightSphere) == shared::SLC_BOUND_TIGHT_SPHERE,
              "Bound values are the shader's SLC_BOUND_*");

#define SLC_NAMED_ENUM(Enum, table)                                                      \
    const char* toString(Enum value) { return nameIn(table, value); }                    \
    bool parse(const std::string& text, Enum& out) { return parseIn(table, text, out); } \
    template <> const std::vector<Enum>& allValues<Enum>() {                             \
        static const std::vector<Enum> values = valuesIn(table);                         \
        return values;                                                                   \
    }
SLC_NAMED_ENUM(Method, kMethods)
SLC_NAMED_ENUM(Bound, kBounds)
SLC_NAMED_ENUM(VplKinds, kVplKinds)
SLC_NAMED_ENUM(Conservative, kConservatives)
SLC_NAMED_ENUM(LightType, kLightTypes)
SLC_NAMED_ENUM(TimingClock, kTimingClocks)
SLC_NAMED_ENUM(Temporal, kTemporals)
SLC_NAMED_ENUM(TemporalChange, kTemporalChanges)
SLC_NAMED_ENUM(FilterEdge, kFilterEdges)
SLC_NAMED_ENUM(GlossyVpls, kGlossyVpls)
SLC_NAMED_ENUM(SiteSampling, kSiteSampling)
SLC_NAMED_ENUM(Visibility, kVisibilities)
#undef SLC_NAMED_ENUM

MethodTraits methodTraits(Method method) {
    for (const MethodRow& row : kMethods)
        if (row.value == method) return row.traits;
    return {};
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

}  // namespace slc
