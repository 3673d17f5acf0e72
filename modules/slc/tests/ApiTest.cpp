// CPU tests of the module's API without a GL context: settings validation, enum names, interleave classes.
#include <slc/slc.h>

#include <gtest/gtest.h>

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
    s = {};
    s.vplSites = slc::kMaxVplSites + 1;
    EXPECT_NE(slc::validate(s).find("VPL sites"), std::string::npos);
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

TEST(ApiTest, ShuffleIsAPermutationKeyedOnTheSeed) {
    const auto a = slc::shuffleSites(4096, 1), b = slc::shuffleSites(4096, 1), c = slc::shuffleSites(4096, 2);
    EXPECT_EQ(a, b);
    EXPECT_NE(a, c);
    EXPECT_EQ(std::set<std::uint32_t>(a.begin(), a.end()).size(), 4096u);
    EXPECT_EQ(*std::max_element(a.begin(), a.end()), 4095u);
}

TEST(ApiTest, SiteGridTilesTheRsmExactly) {
    for (int sites : {1, 7, 64, 1000, 65536, 65537}) {
        const glm::ivec2 g = slc::siteGrid(sites);
        EXPECT_EQ(g.x * g.y, sites);
        EXPECT_LE(g.x, g.y);
    }
    EXPECT_EQ(slc::siteGrid(65536), glm::ivec2(256, 256));
}

}  // namespace
