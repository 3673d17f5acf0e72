#include "visibility.h"

#include "app.h"
#include "io/image_io.h"
#include "io/output_files.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "scene/scene.h"
#include "sweep.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

namespace slcbench {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr std::uint32_t kTruthSeed = 1000;  // the truth's VPL seeds: 1000, 1001, ... (never a row's 0, 1, ...)

// One row's configuration: the visibility mode and, for `rays`, its threshold.
struct Mode {
    slc::Visibility visibility = slc::Visibility::Off;
    float threshold = 0.0f;  // τ / δ; 0 = the module's default (off and exact ignore it)
};

struct Curve {
    const VisibilityOptions& o;
    fs::path cache;
    std::unique_ptr<engine::GlContext> context;
    std::unique_ptr<engine::Renderer> renderer;
    std::vector<json> rows;

    engine::RenderSettings settings(Mode mode, std::uint32_t seed) const {
        engine::RenderSettings s;
        s.size = o.size;
        s.slc.visibility = mode.visibility;
        s.slc.visibilityRayThreshold = mode.threshold;
        s.slc.seed = s.slc.vplSeed = seed;
        return s;
    }
    // The visible truth of `scene` (the one set with setScene), from the cache or rendered.
    engine::ImageF truth(const std::string& scene) {
        std::ostringstream name;
        name << "visible-truth-" << fs::path(scene).stem().string() << "-" << o.size.x << "x" << o.size.y << "-sets"
             << o.truthSets << "-" << o.commit << ".exr";
        const std::string path = (cache / name.str()).string();
        engine::ImageF mean;
        if (fs::exists(path)) {
            const std::string why = cachedImageProblem(path, o.size, mean);
            if (why.empty()) return mean;
            std::cerr << "slc_bench: cached truth " << path << ": " << why << "; rendering it again\n";
        }
        std::cerr << "slc_bench: visible truth " << name.str() << ": " << o.truthSets << " exact frames\n";
        for (int i = 0; i < o.truthSets; ++i) {
            engine::RenderSettings s = settings({slc::Visibility::Exact, 0.0f}, kTruthSeed + std::uint32_t(i));
            s.slc.filter = false;  // the mean of unfiltered frames converges to the truth; filtered, to its bias
            renderer->render(s);
            const engine::ImageF image = renderer->readIndirect();
            if (i == 0) mean = image, std::fill(mean.pixels.begin(), mean.pixels.end(), 0.0f);
            for (std::size_t p = 0; p < image.pixels.size(); ++p)
                mean.pixels[p] += image.pixels[p] / float(o.truthSets);
        }
        engine::writeExr(path, mean);
        return mean;
    }

    void row(const std::string& scene, Mode mode, const engine::ImageF& t) {
        // The rays a pixel, the walk's nodes a ray and the ray rate: an untimed frame with counters, whose
        // time includes the counters' second shading, after one that compiles their programs. Then one
        // without, which compiles the timed frames' programs.
        engine::RenderSettings counted = settings(mode, 0);
        counted.slc.counters = true;
        for (int warm = 0; warm < 2; ++warm) renderer->render(counted);
        const slc::VisibilityStats v = renderer->slc().stats().visibility;
        renderer->render(settings(mode, 0));
        std::vector<double> ms, mad, accumulated;
        for (int set = 0; set < o.vplSets; ++set) {
            engine::RenderSettings s = settings(mode, std::uint32_t(set));
            ms.push_back(renderer->render(s).totalMs);
            mad.push_back(meanAbsoluteError(renderer->readIndirect(), t));
            if (o.accumulatedFrames == 0) continue;
            s.slc.temporal = slc::Temporal::Accumulate;
            for (int f = 0; f < o.accumulatedFrames; ++f) {
                s.frameIndex = std::uint32_t(f);
                renderer->render(s);
            }
            accumulated.push_back(meanAbsoluteError(renderer->readIndirect(), t));
        }
        auto mean = [](const std::vector<double>& x) {
            double sum = 0.0;
            for (double value : x) sum += value;
            return x.empty() ? 0.0 : sum / double(x.size());
        };
        const double madMean = mean(mad);
        double spread = 0.0;
        for (double x : mad) spread += (x - madMean) * (x - madMean) / double(mad.size());
        json r = {{"kind", "visibility"},
                  {"scene", scene},
                  {"size", {o.size.x, o.size.y}},
                  {"mode", slc::toString(mode.visibility)},
                  {"vpl_sets", o.vplSets},
                  {"frame_ms", engine::median(ms)},
                  {"mad", madMean},
                  {"mad_sd", std::sqrt(spread)},
                  {"truth_sets", o.truthSets},
                  {"commit", o.commit}};
        if (mode.visibility == slc::Visibility::Rays) r["ray_threshold"] = mode.threshold;
        if (mode.visibility != slc::Visibility::Off) {
            r["rays_per_pixel"] = v.raysPerPixel;
            r["nodes_per_ray"] = v.nodesPerRay;
            r["rays_per_second"] = slcrender::raysPerSecond(v, o.size, v.traceMs);
        }
        if (o.accumulatedFrames > 0) {
            r["accumulated_frames"] = o.accumulatedFrames;
            r["mad_accumulated"] = mean(accumulated);
        }
        std::cerr << "slc_bench: " << fs::path(scene).filename().string() << " " << r["mode"].get<std::string>();
        if (mode.visibility == slc::Visibility::Rays) std::cerr << " tau " << mode.threshold;
        std::cerr << ": mad " << madMean << ", " << engine::median(ms) << " ms\n";
        rows.push_back(std::move(r));
    }
};

}  // namespace

int runVisibilityStudy(const VisibilityOptions& o) {
    try {
        if (o.results.empty()) throw std::runtime_error("--visibility-curve needs --results FILE.jsonl");
        Curve curve{
            o, fs::path(o.cache.empty() ? fs::path(o.results).parent_path() / "cache" : fs::path(o.cache)), {}, {}, {}};
        fs::create_directories(curve.cache);
        curve.context = engine::createContext({o.backend, 0, 0, false, nullptr});
        curve.renderer = std::make_unique<engine::Renderer>(curve.context->procAddress(), slc::TimingClock::Auto);
        std::vector<Mode> modes = {{slc::Visibility::Off, 0.0f}};
        for (float threshold : o.thresholds) modes.push_back({slc::Visibility::Rays, threshold});
        modes.push_back({slc::Visibility::Exact, 0.0f});
        for (const std::string& scene : o.scenes) {
            curve.renderer->setScene(engine::loadScene(scene));
            const engine::ImageF t = curve.truth(scene);
            for (const Mode& mode : modes) curve.row(scene, mode, t);
        }
        std::string text;
        for (const json& row : curve.rows) text += row.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
        engine::writeOutputFile(o.results, text);
        std::cerr << "slc_bench: " << curve.rows.size() << " visibility rows in " << o.results << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "slc_bench: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace slcbench
