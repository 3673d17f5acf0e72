// CPU tests of slc_render's command line: every flag, every kind of bad value.
#include "options.h"
#include "render/renderer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include <sys/stat.h>

namespace {

using slcrender::Options;
using slcrender::parseOptions;
using slcrender::UsageError;

TEST(CliTest, DefaultsMatchTheDocumentation) {
    const Options o = parseOptions({});
    EXPECT_EQ(o.scene, "room");
    EXPECT_EQ(o.size, glm::ivec2(960, 540));
    EXPECT_EQ(o.backend, engine::Backend::Auto);
    EXPECT_EQ(o.frames, 1);
    EXPECT_EQ(o.timing, slc::TimingClock::Auto);
    EXPECT_EQ(o.slc.method, slc::Method::Tiled);
    EXPECT_EQ(o.slc.interleave, 0);  // 0 = the module's default, 8
    EXPECT_FLOAT_EQ(o.slc.delta, slcrender::defaultDelta(1.0f));
    EXPECT_TRUE(o.slc.filter);
    EXPECT_FALSE(o.slc.pixelTests);
    EXPECT_FALSE(o.slc.flatCulling);
    EXPECT_FALSE(o.slc.halfZLists);
    EXPECT_FALSE(o.slc.counters);
    EXPECT_FALSE(o.slc.glossyReceivers);
    EXPECT_FALSE(o.slc.receiverRoulette);
    EXPECT_EQ(o.slc.minDistance, 0.0f);
}

TEST(CliTest, EveryFlagIsParsed) {
    const Options o = parseOptions({"--scene",
                                    "caustic",
                                    "--size",
                                    "320x200",
                                    "--backend",
                                    "osmesa",
                                    "--out",
                                    "a.exr",
                                    "--png",
                                    "a.png",
                                    "--stats",
                                    "a.json",
                                    "--frames",
                                    "5",
                                    "--gbuffer",
                                    "g.exr",
                                    "--timing",
                                    "query",
                                    "--exposure",
                                    "2",
                                    "--method",
                                    "reference",
                                    "--bound",
                                    "tight-sphere",
                                    "--vpls",
                                    "4096",
                                    "--vpl-kinds",
                                    "glossy",
                                    "--delta",
                                    "0.5",
                                    "--seed",
                                    "7",
                                    "--vpl-seed",
                                    "9",
                                    "--interleave",
                                    "4",
                                    "--tile",
                                    "8",
                                    "--filter",
                                    "off",
                                    "--pixel-tests",
                                    "on",
                                    "--cull",
                                    "flat",
                                    "--tile-lists",
                                    "halfz",
                                    "--heatmap-of",
                                    "evaluations",
                                    "--indirect",
                                    "i.exr",
                                    "--dump-vpls",
                                    "v.json",
                                    "--counters",
                                    "--glossy-receivers",
                                    "on",
                                    "--indirect-specular",
                                    "s.exr",
                                    "--receiver-roulette",
                                    "on",
                                    "--min-distance",
                                    "0.25",
                                    "--conservative",
                                    "gs",
                                    "--rsm-size",
                                    "256",
                                    "--shadow-size=1024"});
    EXPECT_EQ(o.scene, "caustic");
    EXPECT_EQ(o.size, glm::ivec2(320, 200));
    EXPECT_EQ(o.backend, engine::Backend::OSMesa);
    EXPECT_EQ(o.outExr, "a.exr");
    EXPECT_EQ(o.outPng, "a.png");
    EXPECT_EQ(o.outStats, "a.json");
    EXPECT_EQ(o.frames, 5);
    EXPECT_EQ(o.outGbuffer, "g.exr");
    EXPECT_EQ(o.timing, slc::TimingClock::Query);
    EXPECT_FLOAT_EQ(o.exposure, 2.0f);
    EXPECT_EQ(o.slc.method, slc::Method::Reference);
    EXPECT_EQ(o.slc.bound, slc::Bound::TightSphere);
    EXPECT_EQ(o.slc.vplSites, 4096);
    EXPECT_EQ(o.slc.kinds, slc::VplKinds::Glossy);
    EXPECT_FLOAT_EQ(o.slc.delta, 0.5f);
    EXPECT_EQ(o.slc.seed, 7u);
    EXPECT_EQ(o.slc.vplSeed, 9u);
    EXPECT_EQ(o.slc.interleave, 4);
    EXPECT_EQ(o.slc.tile, 8);
    EXPECT_FLOAT_EQ(o.slc.minDistance, 0.25f);
    EXPECT_FALSE(o.slc.filter);
    EXPECT_TRUE(o.slc.pixelTests);
    EXPECT_TRUE(o.slc.flatCulling);
    EXPECT_TRUE(o.slc.halfZLists);
    EXPECT_EQ(o.heatmapOf, engine::HeatmapCount::Evaluations);
    EXPECT_EQ(o.outIndirect, "i.exr");
    EXPECT_TRUE(o.slc.glossyReceivers);
    EXPECT_TRUE(o.slc.receiverRoulette);
    EXPECT_EQ(o.outIndirectSpecular, "s.exr");
    EXPECT_EQ(o.outDumpVpls, "v.json");
    EXPECT_TRUE(o.slc.counters);
    EXPECT_EQ(o.slc.conservative, slc::Conservative::GeometryShader);
    EXPECT_EQ(o.rsmSize, 256);
    EXPECT_EQ(o.shadowSize, 1024);
}

// --rsm-size auto (the default) gives each VPL site a texel of its own: the smallest power of two of at
// least 512 whose square holds the sites.
TEST(CliTest, TheHeatmapCountsEachOfItsNames) {
    EXPECT_EQ(parseOptions({}).heatmapOf, engine::HeatmapCount::Positives);
    EXPECT_EQ(parseOptions({"--heatmap-of", "positives"}).heatmapOf, engine::HeatmapCount::Positives);
    EXPECT_EQ(parseOptions({"--heatmap-of", "rays"}).heatmapOf, engine::HeatmapCount::Rays);
}

TEST(CliTest, AutoRsmSizeHoldsATexelPerSite) {
    EXPECT_EQ(parseOptions({}).rsmSize, 0);
    EXPECT_EQ(parseOptions({"--rsm-size", "auto"}).rsmSize, 0);
    engine::RenderSettings settings;
    for (const auto& [sites, size] : std::vector<std::pair<int, int>>{
             {0, 512}, {65536, 512}, {262144, 512}, {262145, 1024}, {1048576, 1024}, {4194304, 2048}}) {
        settings.slc.vplSites = sites;
        EXPECT_EQ(engine::resolvedRsmSize(settings), size) << sites << " sites";
    }
    settings.rsmSize = 256;
    EXPECT_EQ(engine::resolvedRsmSize(settings), 256) << "an explicit size is kept";
}

TEST(CliTest, DefaultDeltaFollowsExposure) {
    EXPECT_FLOAT_EQ(parseOptions({"--exposure", "4"}).slc.delta, slcrender::defaultDelta(4.0f));
    EXPECT_FLOAT_EQ(parseOptions({"--exposure", "4", "--delta", "0.1"}).slc.delta, 0.1f);
}

TEST(CliTest, BadValuesAreUsageErrors) {
    const std::vector<std::vector<std::string>> bad = {
        {"--size", "0x-3"},
        {"--size", "640"},
        {"--size", "axb"},
        {"--size", "20000x10"},
        {"--backend", "vulkan"},
        {"--backend", "glfw"},
        {"--frames", "0"},
        {"--frames", "2.5"},
        {"--timing", "gpu"},
        {"--exposure", "-1"},
        {"--exposure", "nan"},
        {"--method", "fast"},
        {"--bound", "box"},
        {"--visibility", "some"},
        {"--visibility-epsilon", "0"},
        {"--visibility-epsilon", "0.5"},
        {"--visibility-rays", "-1"},
        {"--visibility-rays", "1e7"},
        {"--visibility-rays", "nan"},
        {"--vpls", "0"},
        {"--vpls", "-5"},
        {"--vpls", "99999999999"},
        {"--vpl-kinds", "some"},
        {"--delta", "0"},
        {"--delta", "inf"},
        {"--seed", "-1"},
        {"--seed", "4294967296"},
        {"--vpl-seed", "x"},
        {"--interleave", "0"},
        {"--interleave", "33"},
        {"--tile", "0"},
        {"--filter", "yes"},
        {"--pixel-tests", "1"},
        {"--cull", "tree"},
        {"--tile-lists", "quad"},
        {"--glossy-receivers", "yes"},
        {"--receiver-roulette", "2"},
        {"--min-distance", "-0.1"},
        {"--min-distance", "inf"},
        {"--min-distance", "1e13"},
        {"--min-distance", "x"},
        {"--indirect-specular", "s.exr"},
        {"--indirect-specular", "s.exr", "--glossy-receivers", "off"},
        {"--heatmap-of", "hue"},
        {"--conservative", "sw"},
        {"--rsm-size", "8"},
        {"--shadow-size", "99999"},
        {"--vpls", "10", "--interleave", "8"},
        {"--unknown"},
        {"--out"},
        {"--counters=1"},
        {"positional"},
    };
    for (const auto& args : bad) EXPECT_THROW(parseOptions(args), UsageError) << args.front();
}

TEST(CliTest, HelpListsEveryFlag) {
    EXPECT_TRUE(parseOptions({"--help"}).help);
    const std::string text = slcrender::usage();
    for (const char* flag : {"--scene",
                             "--size",
                             "--backend",
                             "--out",
                             "--png",
                             "--stats",
                             "--frames",
                             "--gbuffer",
                             "--timing",
                             "--method",
                             "--bound",
                             "--vpls",
                             "--vpl-kinds",
                             "--delta",
                             "--seed",
                             "--vpl-seed",
                             "--interleave",
                             "--filter",
                             "--indirect",
                             "--dump-vpls",
                             "--counters",
                             "--tile",
                             "--conservative",
                             "--exposure",
                             "--allow-outside-assets",
                             "--pixel-tests",
                             "--cull",
                             "--tile-lists",
                             "--heatmap-of",
                             "--glossy-receivers",
                             "--indirect-specular",
                             "--receiver-roulette",
                             "--min-distance",
                             "--path",
                             "--temporal",
                             "--temporal-change",
                             "--history-cap",
                             "--filter-edge",
                             "--glossy-vpls",
                             "--site-sampling"})
        EXPECT_NE(text.find(flag), std::string::npos) << flag;
}

// Values whose products overflow, directions whose length overflows in float, an exposure whose default δ
// falls below the smallest one, and two outputs on one path: each a usage error naming the flag.
TEST(CliTest, ExtremeValuesAndCollidingOutputsAreUsageErrors) {
    auto why = [](const std::vector<std::string>& args) -> std::string {
        try {
            parseOptions(args);
        } catch (const UsageError& e) {
            return e.what();
        }
        return "";
    };
    EXPECT_NE(why({"--light", "spot,0,2,0,0,-1,0,3e38,1,1,1"}).find("colour × intensity"), std::string::npos);
    EXPECT_NE(why({"--light", "spot,0,2,0,0,-1,0,1,1,1,3.4e38"}).find("colour × intensity"), std::string::npos);
    EXPECT_NE(why({"--exposure", "1e19"}).find("--exposure"), std::string::npos) << why({"--exposure", "1e19"});
    EXPECT_EQ(why({"--exposure", "1e19", "--delta", "1"}), "");
    EXPECT_NE(why({"--out", "x", "--png", "x"}).find("both write"), std::string::npos);
    EXPECT_NE(why({"--stats", "a/../s.json", "--dump-vpls", "s.json"}).find("both write"), std::string::npos);
    // 1e30 W/sr itself is allowed (SceneGLTest renders it finite).
    EXPECT_EQ(why({"--light", "spot,0,2,0,0,-1,0,1,1,1,1e30"}), "");
    // A direction of length 1e20 (its square overflows float) is normalized, not zeroed.
    const slcrender::Options o =
        parseOptions({"--light", "spot,0,2,0,0,-1e20,0,1,1,1,10", "--camera", "0,1,3,1e20,0,-1e20"});
    EXPECT_FLOAT_EQ(o.light->direction.y, -1.0f);
    EXPECT_NEAR(o.camera->direction.x, 0.70710678f, 1e-6f);
    EXPECT_NEAR(o.camera->direction.z, -0.70710678f, 1e-6f);
    EXPECT_TRUE(parseOptions({"--allow-outside-assets"}).allowOutsideAssets);
    EXPECT_FALSE(parseOptions({}).allowOutsideAssets);
}

// An empty path (an unset shell variable) wrote nothing and exited 0: each file flag refuses it by name.
TEST(CliTest, EmptyPathsAreUsageErrors) {
    for (const char* flag : {"--scene", "--out", "--png", "--stats", "--gbuffer", "--indirect", "--indirect-specular",
                             "--dump-vpls", "--heatmap"}) {
        try {
            parseOptions({flag, ""});
            ADD_FAILURE() << flag << " '' was accepted";
        } catch (const UsageError& e) {
            EXPECT_NE(std::string(e.what()).find(flag), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
        }
    }
}

// Integers are digits (and a leading '-'): strtol's white space and '+' passed " 96x54" and "+96x+54".
TEST(CliTest, IntegersWithSpacesOrPlusSignsAreUsageErrors) {
    for (const char* size : {" 96x54", "96x 54", "+96x+54", "96x+54", "\t96x54"})
        EXPECT_THROW(parseOptions({"--size", size}), UsageError) << "'" << size << "'";
    for (const char* count : {" 64", "+64", "0x40"}) EXPECT_THROW(parseOptions({"--vpls", count}), UsageError) << count;
    EXPECT_THROW(parseOptions({"--exposure", " 2"}), UsageError);
    EXPECT_EQ(parseOptions({"--size", "96x54"}).size, glm::ivec2(96, 54));
}

// Subnormal numbers are finite numbers: strtof's ERANGE for them refused 1e-38 as "not a finite number".
TEST(CliTest, SubnormalNumbersAreAccepted) {
    EXPECT_FLOAT_EQ(parseOptions({"--exposure", "1e-38"}).exposure, 1e-38f);
    EXPECT_FLOAT_EQ(parseOptions({"--roughness-scale", "1e-38"}).roughnessScale, 1e-38f);
    EXPECT_FLOAT_EQ(parseOptions({"--min-distance", "1e-38"}).slc.minDistance, 1e-38f);
    EXPECT_NO_THROW(parseOptions({"--camera", "0,1e-38,1,0,0,-1"}));
    EXPECT_NO_THROW(parseOptions({"--light", "spot,0,1,0,0,-1e-38,-1,1,1,1,1e-38"}));
    EXPECT_THROW(parseOptions({"--exposure", "1e39"}), UsageError);  // beyond float: not finite
}

}  // namespace

namespace {

// A path file in the scratch folder, for parseOptions to read.
std::string pathFile(const std::string& name, const std::string& json) {
    const std::string path = ::testing::TempDir() + "slc_cli_path_" + name + ".json";
    FILE* f = std::fopen(path.c_str(), "wb");
    std::fputs(json.c_str(), f);
    std::fclose(f);
    return path;
}
std::string usageError(const std::vector<std::string>& args) {
    try {
        parseOptions(args);
    } catch (const UsageError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST(CliTest, TemporalFlagsAreParsed) {
    const Options o = parseOptions({"--temporal", "accumulate", "--temporal-change", "reset", "--history-cap", "64"});
    EXPECT_EQ(o.slc.temporal, slc::Temporal::Accumulate);
    EXPECT_EQ(o.slc.temporalChange, slc::TemporalChange::Reset);
    EXPECT_EQ(o.slc.historyCap, 64);
    const Options d = parseOptions({});
    EXPECT_EQ(d.slc.temporal, slc::Temporal::Off);
    EXPECT_EQ(d.slc.temporalChange, slc::TemporalChange::Gradient);
    EXPECT_EQ(slc::resolveDefaults(d.slc).historyCap, slc::kDefaultHistoryCap);
    EXPECT_NE(usageError({"--temporal", "on"}).find("--temporal: expected off, accumulate"), std::string::npos);
    EXPECT_NE(usageError({"--history-cap", "0"}).find("--history-cap"), std::string::npos);
}

// A path: its keys interpolate camera and light (position linear, direction renormalized), the nearest key
// holds outside them, and the frame count is the path's.
TEST(CliTest, APathInterpolatesItsKeys) {
    const std::string file = pathFile("ok", R"({"frames": 5, "keys": [
        {"frame": 1, "camera": "0,1,3,0,0,-1,60", "light": "spot,0,2,0,0,-1,0,1,1,1,10"},
        {"frame": 3, "camera": "2,1,3,1,0,0", "light": "spot,1,2,0,0,-1,0,1,1,1,30"}]})");
    const Options o =
        parseOptions({"--path", file, "--png", "out/f%04d.png", "--out", "f%d.exr", "--dump-vpls", "v%02d.json"});
    ASSERT_TRUE(o.path);
    EXPECT_EQ(o.frames, 5);
    const auto c0 = o.path->cameraAt(0), c2 = o.path->cameraAt(2), c4 = o.path->cameraAt(4);
    ASSERT_TRUE(c0 && c2 && c4);
    EXPECT_EQ(c0->position, glm::vec3(0, 1, 3));  // before the first key: the first key
    EXPECT_EQ(c2->position, glm::vec3(1, 1, 3));
    EXPECT_NEAR(c2->direction.x, 0.70710678f, 1e-6f);
    EXPECT_NEAR(c2->direction.z, -0.70710678f, 1e-6f);
    EXPECT_EQ(c4->position, glm::vec3(2, 1, 3));  // after the last: the last
    // A field of view set by one key only is the nearer key's (the scene's, 0, for the other; a tie goes
    // to the later key).
    EXPECT_EQ(o.path->cameraAt(1)->yfovDegrees, 60.0f);
    EXPECT_EQ(c2->yfovDegrees, 0.0f);
    const auto l2 = o.path->lightAt(2);
    ASSERT_TRUE(l2);
    EXPECT_EQ(l2->position, glm::vec3(0.5f, 2, 0));
    EXPECT_EQ(l2->intensity, 20.0f);
    EXPECT_EQ(slcrender::framePatternPath("out/f%04d.png", 7), "out/f0007.png");
    EXPECT_EQ(slcrender::framePatternPath("a%%b%dc", 12), "a%b12c");
    // A path the viewer records reads back to the same values.
    const slcrender::FramePath back = slcrender::parsePathJson("test", slcrender::pathJson(*o.path));
    EXPECT_EQ(back.frames, 5);
    ASSERT_EQ(back.keys.size(), 2u);
    EXPECT_EQ(back.cameraAt(2)->direction, c2->direction);
    EXPECT_EQ(back.lightAt(3)->intensity, 30.0f);
    // No camera key: the scene's.
    EXPECT_FALSE(
        parseOptions(
            {"--path",
             pathFile("light", R"({"frames": 2, "keys": [{"frame": 0, "light": "point,0,1,0,0,0,0,1,1,1,5"}]})")})
            .path->cameraAt(1));
}

TEST(CliTest, HexadecimalFloatsAreUsageErrors) {
    // strtof reads C's hexadecimal floats; the integer flags refuse 0x10, so the float flags do too.
    for (const std::vector<std::string>& args :
         std::vector<std::vector<std::string>>{{"--exposure", "0x10"},
                                               {"--exposure", "0x1p4"},
                                               {"--delta", "0x1p-3"},
                                               {"--camera", "0x1p0,1,3,0,0,-1"},
                                               {"--light", "spot,0,2,0,0,-1,0,1,1,1,0X10"}})
        EXPECT_THROW(parseOptions(args), UsageError) << args[0] << " " << args[1];
}

TEST(CliTest, FieldsOfViewBelowAMillionthOfADegreeAreUsageErrors) {
    // 1e-30 and 1e-45 degrees rendered black with exit 0.
    for (const char* fov : {"1e-30", "1e-45", "9e-7", "0", "180"})
        EXPECT_THROW(parseOptions({"--camera", std::string("0,1,3,0,0,-1,") + fov}), UsageError) << fov;
    EXPECT_FLOAT_EQ(parseOptions({"--camera", "0,1,3,0,0,-1,1e-6"}).camera->yfovDegrees, 1e-6f);
    EXPECT_FLOAT_EQ(parseOptions({"--camera", "0,1,3,0,0,-1,179.99999"}).camera->yfovDegrees, 179.99999f);
}

TEST(CliTest, AnExposureThatMakesTheDefaultDeltaInfiniteIsNamed) {
    try {
        parseOptions({"--exposure", "1e-45"});
        ADD_FAILURE() << "accepted";
    } catch (const UsageError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("--exposure ", 0), 0u) << e.what();  // it named delta
    }
}

TEST(CliTest, APathFromADeviceAFifoOrAHugeFileIsRefusedBeforeItIsRead) {
    // /dev/zero read 2 GB and aborted on bad_alloc, /dev/urandom grew without end, a FIFO blocked on open.
    for (const char* device : {"/dev/zero", "/dev/urandom"})
        EXPECT_NE(usageError({"--path", device}).find("not a regular file"), std::string::npos) << device;
    const std::string fifo = ::testing::TempDir() + "slc_path_fifo";
    std::remove(fifo.c_str());
    ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_NE(usageError({"--path", fifo}).find("not a regular file"), std::string::npos);
    std::remove(fifo.c_str());
    const std::string huge = pathFile("huge", "{}");
    std::filesystem::resize_file(huge, slcrender::kMaxPathFileBytes + 1);  // sparse: no disk used
    EXPECT_NE(usageError({"--path", huge}).find("more than a path file's limit"), std::string::npos);
}

TEST(CliTest, EveryInterpolatedFrameOfAPathIsChecked) {
    // Each key passes colour x intensity <= 1e30, but halfway the light is 5e29 x 5e29 (f1.exr was 99 % NaN).
    const std::string product = pathFile("product", R"({"frames": 3, "keys": [
        {"frame": 0, "light": "spot,0,2.8,0,0,-1,0,1,1,1,1e30"},
        {"frame": 2, "light": "spot,0,2.8,0,0,-1,0,1e30,1e30,1e30,1"}]})");
    EXPECT_NE(usageError({"--path", product}).find("frame 1 (between keys at frames 0 and 2): colour × intensity"),
              std::string::npos)
        << usageError({"--path", product});
    // Positions that each key allows but whose difference overflows.
    const std::string far = pathFile("far", R"({"frames": 3, "keys": [
        {"frame": 0, "camera": "-3e38,1,3,0,0,-1"}, {"frame": 2, "camera": "3e38,1,3,0,0,-1"}]})");
    EXPECT_NE(usageError({"--path", far}).find("frame 1: the interpolated camera position is not finite"),
              std::string::npos)
        << usageError({"--path", far});
}

TEST(CliTest, BadPathsAndPatternsAreUsageErrorsNamingTheKey) {
    const std::string good = pathFile("good", R"({"frames": 3, "keys": [{"frame": 0, "camera": "0,1,3,0,0,-1"}]})");
    struct Case {
        std::vector<std::string> args;
        const char* expected;
    };
    const Case cases[] = {
        {{"--path", pathFile("unknown", R"({"frames": 3, "keys": [], "speed": 2})")}, "unknown key 'speed'"},
        {{"--path", pathFile("keyunknown", R"({"frames": 3, "keys": [{"frame": 0, "fov": 3}]})")},
         "keys[0]: unknown key 'fov'"},
        {{"--path", pathFile("order", R"({"frames": 3, "keys": [{"frame": 1}, {"frame": 1}]})")},
         "keys[1].frame: frames must increase"},
        {{"--path", pathFile("beyond", R"({"frames": 3, "keys": [{"frame": 3}]})")},
         "keys[0].frame: expected an integer in [0, frames − 1 = 2]"},
        {{"--path", pathFile("camera", R"({"frames": 3, "keys": [{"frame": 0, "camera": "0,1,3,0,0"}]})")},
         "keys[0].camera: expected 6 to 7"},
        {{"--path", pathFile("light", R"({"frames": 3, "keys": [{"frame": 0, "light": "lamp,0,1"}]})")},
         "keys[0].light: expected spot"},
        {{"--path", pathFile("frames", R"({"keys": []})")}, "frames: expected an integer"},
        {{"--path", pathFile("json", R"({"frames": 3,)")}, "not JSON"},
        {{"--path", "/nonexistent/p.json"}, "cannot read"},
        {{"--path", good, "--frames", "4"}, "--frames and --path"},
        {{"--path", good, "--png", "out.png"}, "--png: with --path, 'out.png' needs one frame number conversion"},
        {{"--path", good, "--out", "a%d%d.exr"}, "--out: 'a%d%d.exr' has more than one"},
        {{"--path", good, "--indirect", "a%s.exr"}, "--indirect: 'a%s.exr': a frame pattern takes %d or %0Nd"},
        {{"--path", good, "--dump-vpls", "v.json"}, "--dump-vpls: with --path"},
    };
    for (const Case& c : cases) {
        const std::string why = usageError(c.args);
        EXPECT_NE(why.find(c.expected), std::string::npos) << "got '" << why << "', expected '" << c.expected << "'";
    }
    EXPECT_EQ(usageError({"--path", good, "--png", "f%%%03d.png", "--stats", "s.json"}), "");  // --stats is one file
}

TEST(CliTest, OutputsThatNameOneFileInAnyFrameAreUsageErrors) {
    // Frame 10 of c%d.exr is frame 0 of c1%d.exr; the stats or a frame's PNG replaced a frame's file, exit 0.
    const std::string twelve = pathFile("twelve", R"({"frames": 12, "keys": []})");
    EXPECT_EQ(usageError({"--path", twelve, "--out", "c%d.exr", "--gbuffer", "c1%d.exr"}),
              "--gbuffer (frame 0) and --out (frame 10) both write 'c10.exr'");  // the first of them
    EXPECT_NE(
        usageError({"--path", twelve, "--dump-vpls", "s%d.json", "--stats", "s3.json"}).find("both write 's3.json'"),
        std::string::npos);
    EXPECT_NE(usageError({"--path", twelve, "--png", "f%d.png", "--stats", "f1.png"}).find("both write 'f1.png'"),
              std::string::npos);
    EXPECT_EQ(usageError({"--path", twelve, "--out", "c%d.exr", "--gbuffer", "g%d.exr", "--stats", "c.json"}), "");
    // Through a link: a folder that leads to another one.
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "slc_cli_outputs";
    std::filesystem::create_directories(folder / "real");
    std::filesystem::remove(folder / "link");
    std::filesystem::create_directory_symlink(folder / "real", folder / "link");
    EXPECT_NE(usageError({"--out", (folder / "real/x.exr").string(), "--indirect", (folder / "link/x.exr").string()})
                  .find("both write"),
              std::string::npos);
}
