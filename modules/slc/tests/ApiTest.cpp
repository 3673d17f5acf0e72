// CPU tests of the module's API without a GL context: settings validation and default resolution, every
// enum's names, interleave classes, and the named stages of program descriptions.
#include <glkit/shader.h>
#include <slc/rsm.h>
#include <slc/shared.h>
#include <slc/slc.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <algorithm>
#include <set>

namespace {

TEST(ApiTest, DefaultSettingsAreValid) { EXPECT_EQ(slc::validate(slc::Settings{}), ""); }

TEST(ApiTest, BadSettingsAreExplained) {
    slc::Settings s;
    s.delta = -1.0f;
    EXPECT_NE(slc::validate(s).find("delta"), std::string::npos);
    s = {};
    s.interleave = 64;
    EXPECT_NE(slc::validate(s).find("interleave"), std::string::npos);
    s = {};
    s.vplSites = 10;  // fewer than 8² classes
    EXPECT_NE(slc::validate(s).find("at least interleave"), std::string::npos);
    for (int kg : {3, 16, -1}) {
        slc::Settings g;
        g.interleave = 8;
        g.glossyInterleave = kg;
        EXPECT_NE(slc::validate(g).find("glossy interleave must be a divisor of interleave 8"), std::string::npos)
            << kg;
    }
    slc::Settings g;
    g.interleave = 6;
    EXPECT_EQ(slc::resolveDefaults(g).glossyInterleave, 3);
    g.interleave = 5;
    EXPECT_EQ(slc::resolveDefaults(g).glossyInterleave, 5);
    EXPECT_EQ(slc::resolveDefaults(slc::Settings{}).glossyInterleave, 4);
    s = {};
    s.vplSites = slc::kMaxVplSites + 1;
    EXPECT_NE(slc::validate(s).find("VPL sites"), std::string::npos);
    // VplKinds is no bitmask: a value outside its list rendered black.
    s = {};
    s.kinds = slc::VplKinds(7);
    EXPECT_NE(slc::validate(s).find("kinds must be one of all, diffuse, glossy (got 7)"), std::string::npos)
        << slc::validate(s);
    slc::FrameInputs in;
    in.size = {4, 4};
    in.depth = 1;
    in.rsmSize = {4, 4};
    EXPECT_EQ(slc::validate(in), "");
    in.sceneVplKinds = slc::VplKinds(9);
    EXPECT_EQ(slc::validate(in), "sceneVplKinds must be one of all, diffuse, glossy (got 9)");
    // Every enum of the settings within its list (issue 40: Bound(9), Temporal(5), FilterEdge(4) were accepted).
    auto refused = [](const slc::Settings& bad, const char* field) {
        EXPECT_NE(slc::validate(bad).find(std::string(field) + " must be one of"), std::string::npos)
            << field << ": " << slc::validate(bad);
    };
    s = {};
    s.bound = slc::Bound(9);
    refused(s, "bound");
    s = {};
    s.temporal = slc::Temporal(5);
    refused(s, "temporal");
    s = {};
    s.temporalChange = slc::TemporalChange(3);
    refused(s, "temporalChange");
    s = {};
    s.filterEdge = slc::FilterEdge(4);
    refused(s, "filterEdge");
    s = {};
    s.glossyVpls = slc::GlossyVpls(2);
    refused(s, "glossyVpls");
    s = {};
    s.siteSampling = slc::SiteSampling(2);
    refused(s, "siteSampling");
    s = {};
    s.conservative = slc::Conservative(3);
    refused(s, "conservative");
    in.sceneVplKinds = slc::VplKinds::All;
    in.light.type = slc::LightType(3);
    EXPECT_EQ(slc::validate(in), "light.type must be one of spot, directional, point (got 3)");
    in.light.type = slc::LightType::Spot;
    // Inputs that gave E = 0 without a word (a NaN light position or view, a zero or NaN direction, an all-zero
    // projection) and a rank-1 previous view-projection (history accepted from anywhere on one plane: 8.7x).
    auto inputRefused = [&](const slc::FrameInputs& bad, const char* field) {
        EXPECT_NE(slc::validate(bad).find(field), std::string::npos) << field << ": " << slc::validate(bad);
    };
    slc::FrameInputs bad = in;
    bad.light.position.x = std::nanf("");
    inputRefused(bad, "light.position must be finite");
    bad = in;
    bad.light.direction = glm::vec3(0.0f);
    inputRefused(bad, "light.direction");
    bad.light.type = slc::LightType::Directional;
    inputRefused(bad, "light.direction");
    bad.light.direction = glm::vec3(std::nanf(""), -1.0f, 0.0f);
    inputRefused(bad, "light.direction");
    bad = in;
    bad.light.type = slc::LightType::Point;  // its direction is unused
    bad.light.direction = glm::vec3(0.0f);
    EXPECT_EQ(slc::validate(bad), "");
    bad = in;
    bad.view[3][0] = std::nanf("");
    inputRefused(bad, "FrameInputs::view has a non-finite element");
    bad = in;
    bad.proj = glm::mat4(0.0f);
    inputRefused(bad, "FrameInputs::proj is singular");
    bad = in;
    bad.previousViewProj = glm::mat4(0.0f);
    bad.previousViewProj[3][3] = 1.0f;  // w only
    inputRefused(bad, "FrameInputs::previousViewProj is singular");
    bad.previousViewProj = glm::mat4(0.0f);  // all zero: a still camera
    EXPECT_EQ(slc::validate(bad), "");
    // Visibility: the enum within its values, ε and τ within their ranges.
    s = {};
    s.visibility = slc::Visibility(7);
    EXPECT_NE(slc::validate(s).find("visibility must be one of off, exact, rays (got 7)"), std::string::npos)
        << slc::validate(s);
    for (float epsilon : {-1.0f, 0.5f, std::nanf("")}) {
        s = {};
        s.visibilityEpsilon = epsilon;
        EXPECT_NE(slc::validate(s).find("visibilityEpsilon"), std::string::npos) << epsilon;
    }
    for (float threshold : {-1.0f, 2e6f, std::numeric_limits<float>::infinity()}) {
        s = {};
        s.visibilityRayThreshold = threshold;
        EXPECT_NE(slc::validate(s).find("visibilityRayThreshold"), std::string::npos) << threshold;
    }
    EXPECT_EQ(slc::resolveDefaults(slc::Settings{}).visibilityRayThreshold, slc::kDefaultVisibilityRayThreshold);
}

TEST(ApiTest, EnumNamesRoundTrip) {
    for (slc::Method m : {slc::Method::NoCull, slc::Method::Reference, slc::Method::Tiled, slc::Method::Splat,
                          slc::Method::Clustered}) {
        slc::Method back{};
        ASSERT_TRUE(slc::parse(slc::toString(m), back));
        EXPECT_EQ(back, m);
    }
    slc::Bound b{};
    EXPECT_TRUE(slc::parse("tight-sphere", b));
    EXPECT_EQ(b, slc::Bound::TightSphere);
    EXPECT_FALSE(slc::parse("box", b));
}

TEST(ApiTest, ClassSlotsPartitionTheSites) {
    for (int sites : {64, 100, 4096, 65536})
        for (int k : {1, 2, 3, 8}) {
            if (sites < k * k) continue;
            const auto slots = slc::classSlots(sites, k);
            ASSERT_EQ(int(slots.size()), k * k);
            std::uint32_t next = 0, lo = ~0u, hi = 0;
            for (const auto& c : slots) {
                EXPECT_EQ(c.first, next);
                next += c.count;
                lo = std::min(lo, c.count);
                hi = std::max(hi, c.count);
                EXPECT_FLOAT_EQ(c.fluxScale, float(sites) / float(c.count));
            }
            EXPECT_EQ(int(next), sites);
            EXPECT_LE(hi - lo, 1u);
        }
}

// Glossy groups (Settings::glossyInterleave): the pixel classes of one glossy group are those whose pixels
// have the group's class at K_g, their runs of slots are one run (the group's), and the classes keep the
// counts they have without groups.
TEST(ApiTest, EachGlossyGroupsClassesAreOneRunOfSlots) {
    for (int sites : {64, 100, 4096, 65537})
        for (auto [k, kg] : {std::pair{8, 4}, std::pair{8, 2}, std::pair{6, 3}, std::pair{4, 1}, std::pair{3, 3}}) {
            const auto plain = slc::classSlots(sites, k), slots = slc::classSlots(sites, k, kg);
            const auto groups = slc::glossyGroupSlots(sites, k, kg);
            ASSERT_EQ(int(groups.size()), kg * kg);
            std::vector<std::uint32_t> grouped(groups.size(), 0);
            std::multiset<std::uint32_t> plainCounts, counts;
            for (int c = 0; c < k * k; ++c) {
                plainCounts.insert(plain[std::size_t(c)].count);
                counts.insert(slots[std::size_t(c)].count);
                // A pixel of class c has group (x mod K_g, y mod K_g), whatever pixel of the class it is.
                const int x = c % k + 5 * k, y = c / k + 3 * k, g = slc::glossyGroup(c, k, kg);
                EXPECT_EQ(g, slc::pixelClass(x, y, kg)) << k << "/" << kg << " class " << c;
                const slc::ClassSlots& run = groups[std::size_t(g)];
                EXPECT_GE(slots[std::size_t(c)].first, run.first);
                EXPECT_LE(slots[std::size_t(c)].first + slots[std::size_t(c)].count, run.first + run.count);
                grouped[std::size_t(g)] += slots[std::size_t(c)].count;
            }
            EXPECT_EQ(counts, plainCounts);
            std::uint32_t next = 0;
            for (std::size_t g = 0; g < groups.size(); ++g) {
                EXPECT_EQ(groups[g].count, grouped[g]) << "group " << g << " holds only its members' slots";
                EXPECT_FLOAT_EQ(groups[g].fluxScale, float(sites) / float(groups[g].count));
                next = std::max(next, groups[g].first + groups[g].count);
            }
            EXPECT_EQ(int(next), sites);
            // K_g = K is the layout without groups.
            EXPECT_EQ(slc::classSlots(sites, k, k)[std::size_t(k * k - 1)].first, plain[std::size_t(k * k - 1)].first);
        }
}

// `tiled`'s list owners (slc_tiled_layout.glsl): per kind, every class has one owner, the owner's class is a
// class it owns (a glossy group's canonical class), and slcGroupMember lists exactly the classes it owns,
// each once: the lists a pass writes for owner o are the ones every pixel of those classes walks.
TEST(ApiTest, ListOwnersPartitionTheClasses) {
    using namespace slc::shared;
    for (auto [k, kg] :
         {std::pair{8, 4}, std::pair{8, 2}, std::pair{8, 8}, std::pair{6, 3}, std::pair{4, 1}, std::pair{1, 1}})
        for (std::uint32_t kind : {SLC_KIND_DIFFUSE, SLC_KIND_GLOSSY}) {
            const int owners = slcListOwners(kind, k, kg), step = slcListInterleave(kind, k, kg);
            const int members = (k / step) * (k / step);
            ASSERT_EQ(owners * members, k * k);
            std::vector<int> ownerOf(std::size_t(k * k), -1);
            for (int o = 0; o < owners; ++o) {
                const int c = slcListOwnerClass(kind, o, k, kg);
                EXPECT_EQ(slcListOwner(kind, c, k, kg), o) << k << "/" << kg << " kind " << kind;
                for (int j = 0; j < members; ++j) {
                    const int member = slcGroupMember(c, j, k, step);
                    ASSERT_GE(member, 0);
                    ASSERT_LT(member, k * k);
                    EXPECT_EQ(ownerOf[std::size_t(member)], -1) << "class " << member << " owned twice";
                    ownerOf[std::size_t(member)] = o;
                    EXPECT_EQ(slcListOwner(kind, member, k, kg), o);
                }
            }
            for (int member = 0; member < k * k; ++member) {
                EXPECT_NE(ownerOf[std::size_t(member)], -1) << "class " << member << " has no owner";
                // Diffuse lists are the class's own; glossy ones its glossy group's.
                EXPECT_EQ(ownerOf[std::size_t(member)],
                          kind == SLC_KIND_GLOSSY ? slc::glossyGroup(member, k, kg) : member);
            }
        }
}

TEST(ApiTest, ShuffleIsAPermutationKeyedOnTheSeed) {
    const auto a = slc::shuffleSites(4096, 1), b = slc::shuffleSites(4096, 1), c = slc::shuffleSites(4096, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(std::set<std::uint32_t>(a.begin(), a.end()).size(), 4096u);
    EXPECT_EQ(*std::max_element(a.begin(), a.end()), 4095u);
}

// The module's slot order: the shuffle's partition into classes, each class's sites in Morton order of
// their strata.
TEST(ApiTest, SlotSitesKeepTheShufflesClassesInMortonOrder) {
    for (int sites : {100, 4096, 65537})
        for (int k : {1, 3, 8}) {
            const auto shuffled = slc::shuffleSites(sites, 5), slots = slc::slotSites(sites, k, 5);
            ASSERT_EQ(slots.size(), shuffled.size());
            const glm::ivec2 grid = slc::siteGrid(sites);
            for (const auto& c : slc::classSlots(sites, k)) {
                const auto a = shuffled.begin() + c.first, b = slots.begin() + c.first;
                EXPECT_EQ(std::set<std::uint32_t>(a, a + c.count), std::set<std::uint32_t>(b, b + c.count));
                for (std::uint32_t i = 1; i < c.count; ++i)
                    EXPECT_LT(slc::siteMortonKey(b[i - 1], grid), slc::siteMortonKey(b[i], grid)) << sites << " " << k;
            }
        }
    // Neighbouring strata have neighbouring keys: (x, y) → bits x0 y0 x1 y1 ...
    EXPECT_EQ(slc::siteMortonKey(0u, {4, 4}), 0u);
    EXPECT_EQ(slc::siteMortonKey(1u, {4, 4}), 1u);    // (1, 0)
    EXPECT_EQ(slc::siteMortonKey(4u, {4, 4}), 2u);    // (0, 1)
    EXPECT_EQ(slc::siteMortonKey(15u, {4, 4}), 15u);  // (3, 3)
}

TEST(ApiTest, SiteGridTilesTheRsmExactly) {
    for (int sites : {1, 7, 64, 1000, 65536, 65537}) {
        const glm::ivec2 g = slc::siteGrid(sites);
        EXPECT_EQ(g.x * g.y, sites);
        EXPECT_LE(g.x, g.y);
    }
    EXPECT_EQ(slc::siteGrid(65536), glm::ivec2(256, 256));
}

TEST(ApiTest, ResolveDefaultsReplacesEveryZeroAndNothingElse) {
    const slc::Settings zero = slc::resolveDefaults(slc::Settings{});
    EXPECT_EQ(zero.delta, slc::kDefaultDelta);
    EXPECT_EQ(zero.vplSites, slc::kDefaultVplSites);
    EXPECT_EQ(zero.interleave, slc::kDefaultInterleave);
    EXPECT_EQ(zero.tile, slc::kDefaultTile);
    slc::Settings given;
    given.delta = 0.5f;
    given.vplSites = 100;
    given.interleave = 3;
    given.tile = 7;
    given.method = slc::Method::Splat;
    const slc::Settings kept = slc::resolveDefaults(given);
    EXPECT_EQ(kept.delta, 0.5f);
    EXPECT_EQ(kept.vplSites, 100);
    EXPECT_EQ(kept.interleave, 3);
    EXPECT_EQ(kept.tile, 7);
    EXPECT_EQ(kept.method, slc::Method::Splat);
    // Resolving twice changes nothing.
    const slc::Settings twice = slc::resolveDefaults(zero);
    EXPECT_EQ(twice.delta, zero.delta);
    EXPECT_EQ(twice.vplSites, zero.vplSites);
}

template <class Enum> void expectNamesRoundTrip(std::size_t count) {
    const std::vector<Enum>& values = slc::allValues<Enum>();
    EXPECT_EQ(values.size(), count);
    std::set<std::string> names;
    for (Enum value : values) {
        const std::string name = slc::toString(value);
        EXPECT_NE(name, "?");
        names.insert(name);
        Enum back{};
        ASSERT_TRUE(slc::parse(name, back)) << name;
        EXPECT_EQ(back, value) << name;
        EXPECT_NE(slc::joinedNames<Enum>().find(name), std::string::npos);
    }
    EXPECT_EQ(names.size(), values.size()) << "names are distinct";
    Enum untouched = values.back();
    EXPECT_FALSE(slc::parse("no-such-name", untouched));
    EXPECT_EQ(untouched, values.back()) << "a failed parse leaves the value alone";
}

TEST(ApiTest, EveryPublicEnumHasNamesThatRoundTrip) {
    expectNamesRoundTrip<slc::Method>(5);
    expectNamesRoundTrip<slc::Bound>(3);
    expectNamesRoundTrip<slc::VplKinds>(3);
    expectNamesRoundTrip<slc::Conservative>(3);
    expectNamesRoundTrip<slc::LightType>(3);
    expectNamesRoundTrip<slc::TimingClock>(3);
    expectNamesRoundTrip<slc::Temporal>(2);
    expectNamesRoundTrip<slc::TemporalChange>(2);
    expectNamesRoundTrip<slc::FilterEdge>(2);
    expectNamesRoundTrip<slc::GlossyVpls>(2);
    expectNamesRoundTrip<slc::SiteSampling>(2);
    // The CLI's contract names.
    EXPECT_EQ(slc::joinedNames<slc::Conservative>(), "auto|hw|gs");
    EXPECT_EQ(slc::joinedNames<slc::TimingClock>(), "auto|finish|query");
    EXPECT_EQ(slc::joinedNames<slc::GlossyVpls>(), "patch|point");
    EXPECT_EQ(slc::joinedNames<slc::SiteSampling>(), "strata|importance");
}

TEST(ApiTest, AShaderInTheWrongStageFailsToBuild) {
    EXPECT_THROW(slc::ProgramDesc::computeStage("slc/raster/slc_proxy.vert", "x"), std::invalid_argument);
    EXPECT_THROW(slc::ProgramDesc::rasterStages("slc/raster/slc_splat.frag", "slc/raster/slc_proxy.vert", "x"),
                 std::invalid_argument);
    EXPECT_THROW(slc::ProgramDesc::rasterStages("slc/raster/slc_proxy.vert", "slc/raster/slc_splat.frag", "x")
                     .withGeometryStage("slc/clustered/slc_cluster_assign.frag"),
                 std::invalid_argument);
    try {
        slc::ProgramDesc::computeStage("slc/raster/slc_proxy.vert", "label");
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("slc/raster/slc_proxy.vert"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("compute"), std::string::npos) << e.what();
    }
    const slc::ProgramDesc fine =
        slc::ProgramDesc::rasterStages("a.vert", "b.frag", "ok").withGeometryStage("c.geom").define("N", 3);
    EXPECT_EQ(fine.geometry, "c.geom");
    EXPECT_EQ(fine.defines, std::vector<std::string>{"N 3"});
}

// Hosts whose loader has no #include take the RSM writer as text: the embedded file, whole, including nothing.
TEST(ApiTest, RsmWriterIsAvailableAsText) {
    const std::string text = slc::rsmWriteGlsl();
    for (const char* part : {"void slcWriteRsm(", "vec3 slcRsmTexelFlux(", "layout(location = 3) out vec4 slcRsmOut3;"})
        EXPECT_NE(text.find(part), std::string::npos) << part;
    EXPECT_EQ(text.find("#include"), std::string::npos);
}

}  // namespace
