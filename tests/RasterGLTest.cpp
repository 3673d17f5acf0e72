// GL tests of the raster baselines inside the engine:
//   every cluster list holds every VPL that passes the exact roulette test at a pixel of its cluster;
//   switching method every frame in one process gives each method its own image;
//   the counters work for splat and clustered (same true positives as tiled).
#include "gl_test.h"
#include "small_settings.h"
#include "vpl_record.h"

#include "render/renderer.h"

#include <slc/debug.h>

#include <map>
#include <set>

namespace {

using slctest::GLTest;
using slctest::readTexture;
class RasterGLTest : public GLTest {};

engine::RenderSettings rasterSettings(int sites, int k) {
    engine::RenderSettings settings = slctest::smallSettings({64, 48}, 128, 256, sites);
    settings.slc.interleave = k;
    settings.slc.filter = false;
    settings.slc.seed = 3;
    settings.slc.delta = slc::kDefaultDelta;
    return settings;
}

TEST_F(RasterGLTest, EveryClusterListHoldsEveryContributingVpl) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("caustic"));
    engine::RenderSettings settings = rasterSettings(4096, 2);
    settings.slc.method = slc::Method::Clustered;
    settings.slc.kinds = slc::VplKinds::Glossy;  // the lists kept are those of the last kind shaded
    settings.slc.tile = 4;
    renderer.render(settings);
    const slc::debug::ClusterLists lists = slc::debug::clusterLists(renderer.slc());
    ASSERT_EQ(lists.chunkStart, 0u) << "the test expects a single chunk";
    std::map<std::pair<int, int>, slc::shared::SlcVpl> glossy;  // (class, class index) → record
    for (const slc::Vpl& v : renderer.slc().dumpVpls())
        if (v.glossy) glossy[{v.interleaveClass, v.classIndex}] = slctest::toRecord(v);
    const engine::ImageF g = renderer.readGbuffer();
    const glm::mat4 view = renderer.scene().camera.view();
    const int k = settings.slc.interleave, t = settings.slc.tile;
    int checked = 0;
    for (int row = 0; row < g.height; ++row)
        for (int x = 0; x < g.width; ++x) {
            if (g.at(x, row, 11) == 0.0f) continue;
            const int y = g.height - 1 - row;  // GL rows
            const glm::vec3 p(g.at(x, row, 0), g.at(x, row, 1), g.at(x, row, 2));
            const glm::vec3 n(g.at(x, row, 3), g.at(x, row, 4), g.at(x, row, 5));
            const int c = slc::pixelClass(x, y, k);
            const glm::ivec2 tile = glm::ivec2(x / k, y / k) / t;
            const float depth = -(view * glm::vec4(p, 1.0f)).z;
            const int slice = slc::shared::slcDepthSlice(depth, lists.sliceNear, lists.sliceScale, lists.slices);
            const std::size_t cluster = slc::shared::slcClusterId(c, tile, lists.tiles, slice, lists.slices);
            const std::set<std::uint32_t> list(lists.lists.begin() + lists.offsets[cluster],
                                               lists.lists.begin() + lists.offsets[cluster] + lists.counts[cluster]);
            for (const auto& [key, record] : glossy) {
                if (key.first != c) continue;
                if (!slc::shared::slcEvaluateVpl(record, p, n, settings.slc.delta, true, false).passed) continue;
                ++checked;
                EXPECT_TRUE(list.count(std::uint32_t(key.second)))
                    << "pixel " << x << "," << y << " VPL " << key.second;
            }
        }
    EXPECT_GT(checked, 20);
}

TEST_F(RasterGLTest, SwitchingMethodEveryFrameGivesEachMethodItsOwnImage) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("room"));
    engine::RenderSettings settings = rasterSettings(1024, 4);
    renderer.render(settings);
    const slc::Method methods[] = {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered, slc::Method::NoCull,
                                   slc::Method::Reference};
    std::map<slc::Method, std::vector<glm::vec4>> first;
    for (int round = 0; round < 2; ++round)
        for (slc::Method m : methods) {
            slc::Settings s = settings.slc;
            s.method = m;
            s.bound = round == 0 ? slc::Bound::Ellipsoid : slc::Bound::Sphere;
            renderer.slc().render(renderer.slcInputs(), s, renderer.irradianceTexture());
            const auto image = readTexture(renderer.irradianceTexture(), settings.size);
            if (round == 0) {
                first[m] = image;
                continue;
            }
            for (std::size_t i = 0; i < image.size(); ++i)
                ASSERT_EQ(image[i], first[m][i]) << slc::toString(m) << " changed after switching, pixel " << i;
        }
    // All culling methods give the nocull image; the reference is another image (no roulette).
    EXPECT_EQ(first[slc::Method::Tiled], first[slc::Method::NoCull]);
    EXPECT_EQ(first[slc::Method::Splat], first[slc::Method::NoCull]);
    EXPECT_EQ(first[slc::Method::Clustered], first[slc::Method::NoCull]);
    EXPECT_NE(first[slc::Method::Reference], first[slc::Method::NoCull]);
}

TEST_F(RasterGLTest, CountersWorkForRasterMethods) {
    engine::Renderer renderer(context().procAddress(), slc::TimingClock::Finish);
    renderer.setScene(engine::makeBuiltinScene("caustic"));
    engine::RenderSettings settings = rasterSettings(4096, 2);
    renderer.render(settings);
    std::map<slc::Method, slc::FrameStats> stats;
    for (slc::Method m : {slc::Method::Tiled, slc::Method::Splat, slc::Method::Clustered, slc::Method::NoCull}) {
        slc::Settings s = settings.slc;
        s.method = m;
        s.counters = true;
        renderer.slc().render(renderer.slcInputs(), s, renderer.irradianceTexture());
        stats[m] = renderer.slc().stats();
        ASSERT_TRUE(stats[m].countersValid);
    }
    for (slc::Method m : {slc::Method::Splat, slc::Method::Clustered, slc::Method::Tiled}) {
        EXPECT_DOUBLE_EQ(stats[m].glossy.truePositives, stats[slc::Method::NoCull].glossy.truePositives)
            << slc::toString(m);
        EXPECT_DOUBLE_EQ(stats[m].diffuse.truePositives, stats[slc::Method::NoCull].diffuse.truePositives)
            << slc::toString(m);
        EXPECT_GE(stats[m].glossy.positives, stats[m].glossy.truePositives);
        EXPECT_LT(stats[m].glossy.positives, stats[slc::Method::NoCull].glossy.positives)
            << slc::toString(m) << " culls";
    }
}

}  // namespace
