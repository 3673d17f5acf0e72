#include "temporal.h"

#include "io/output_files.h"
#include "io/image_io.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "sweep.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>

namespace slcbench {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr std::uint32_t kTruthSeed = 1000;  // the truths' VPL seeds: 1000, 1001, ... (never a study's 0..3)

struct StudyErrors {
    double mad = 0.0, relMse = 0.0;
};
// Σ|x − t| / Σ|t| over the pixels and RGB channels, and the sweep's relMSE (sweep.h).
StudyErrors errorsOf(const engine::ImageF& x, const engine::ImageF& t) {
    return {meanAbsoluteError(x, t), compare(x, t).relMse};
}

// A pose of the scene: its camera and light, and a key for the truth's cache file.
struct Pose {
    engine::Camera camera;
    engine::Light light;
    std::string key() const {
        std::ostringstream k;
        k.precision(9);
        for (const glm::vec3& v : {camera.position, camera.target, light.position, light.direction})
            k << v.x << "_" << v.y << "_" << v.z << "_";
        return std::to_string(std::hash<std::string>{}(k.str()));
    }
};

struct Study {
    const TemporalOptions& o;
    fs::path cache;
    std::unique_ptr<engine::GlContext> context;
    std::unique_ptr<engine::Renderer> renderer;
    std::vector<json> rows;
    std::map<std::string, engine::ImageF> truths;

    engine::RenderSettings settings(const slc::Settings& slc) const {
        engine::RenderSettings s;
        s.size = o.size;
        s.slc = slc;
        return s;
    }
    engine::ImageF frame(const Pose& pose, engine::RenderSettings s) {
        renderer->setCamera(pose.camera);
        renderer->setLight(pose.light);
        renderer->render(s);
        return renderer->readIndirect();
    }
    // The converged truth at a pose, from the cache or rendered (the mean of truthSets reference frames).
    const engine::ImageF& truth(const std::string& scene, const Pose& pose) {
        std::ostringstream name;
        name << "truth-" << fs::path(scene).stem().string() << "-" << o.size.x << "x" << o.size.y << "-" << pose.key()
             << "-sets" << o.truthSets << "-sites" << o.truthSites << "-" << o.commit << ".exr";
        const std::string path = (cache / name.str()).string();
        if (auto found = truths.find(path); found != truths.end()) return found->second;
        if (fs::exists(path)) {
            engine::ImageF cached;
            const std::string why = cachedImageProblem(path, o.size, cached);
            if (why.empty()) return truths[path] = cached;
            std::cerr << "slc_bench: cached truth " << path << ": " << why << "; rendering it again\n";
        }
        std::cerr << "slc_bench: truth " << name.str() << ": " << o.truthSets << " reference frames of " << o.truthSites
                  << " sites\n";
        engine::ImageF mean;
        for (int i = 0; i < o.truthSets; ++i) {
            slc::Settings s;
            s.method = slc::Method::Reference;
            s.vplSites = o.truthSites;
            s.interleave = 1;
            s.filter = false;
            s.vplSeed = s.seed = kTruthSeed + std::uint32_t(i);
            s.glossyVpls =
                slc::GlossyVpls::Point;  // the limit both glossy VPL kinds converge to, without the patches' bias
            const engine::ImageF image = frame(pose, settings(s));
            if (i == 0) mean = image, std::fill(mean.pixels.begin(), mean.pixels.end(), 0.0f);
            for (std::size_t p = 0; p < image.pixels.size(); ++p)
                mean.pixels[p] += image.pixels[p] / float(o.truthSets);
        }
        engine::writeExr(path, mean);
        return truths[path] = mean;
    }

    void staticViews(const std::string& scene, const Pose& pose) {
        const engine::ImageF& t = truth(scene, pose);
        std::map<int, std::vector<StudyErrors>> accumulated;
        std::vector<StudyErrors> off;
        const int longest = *std::max_element(o.frames.begin(), o.frames.end());
        for (int set = 0; set < o.vplSets; ++set) {
            slc::Settings s;
            s.seed = s.vplSeed = std::uint32_t(set);
            off.push_back(errorsOf(frame(pose, settings(s)), t));
            s.temporal = slc::Temporal::Accumulate;
            engine::RenderSettings r = settings(s);
            for (int f = 0; f < longest; ++f) {
                r.frameIndex = std::uint32_t(f);
                const engine::ImageF image = frame(pose, r);
                if (std::find(o.frames.begin(), o.frames.end(), f + 1) != o.frames.end())
                    accumulated[f + 1].push_back(errorsOf(image, t));
            }
        }
        auto row = [&](const char* mode, int frames, const std::vector<StudyErrors>& e) {
            double mad = 0.0, rel = 0.0, mad2 = 0.0;
            for (const StudyErrors& x : e)
                mad += x.mad / double(e.size()), rel += x.relMse / double(e.size()),
                    mad2 += x.mad * x.mad / double(e.size());
            rows.push_back({{"kind", "temporal_static"},
                            {"scene", scene},
                            {"size", {o.size.x, o.size.y}},
                            {"mode", mode},
                            {"frames", frames},
                            {"vpl_sets", e.size()},
                            {"mad", mad},
                            {"relmse", rel},
                            {"mad_sd", std::sqrt(std::max(0.0, mad2 - mad * mad))},
                            {"truth_sets", o.truthSets},
                            {"truth_sites", o.truthSites},
                            {"commit", o.commit}});
        };
        for (int frames : o.frames) row("off", frames, off);  // without accumulation, frames add nothing
        for (const auto& [frames, e] : accumulated) row("accumulate", frames, e);
    }

    void path(const std::string& scene, const Pose& still, const char* name) {
        const int total = o.stillFrames + o.movingFrames;
        auto poseAt = [&](int f) {
            Pose p = still;
            const glm::vec3 offset(o.step * float(std::max(0, f - (o.stillFrames - 1))), 0.0f, 0.0f);
            if (std::string(name) == "light") p.light.position += offset;
            else
                p.camera.position += offset, p.camera.target += offset;
            return p;
        };
        for (slc::Temporal mode : {slc::Temporal::Off, slc::Temporal::Accumulate}) {
            slc::Settings s;
            s.temporal = mode;
            engine::RenderSettings r = settings(s);
            renderer->invalidateLight();
            engine::ImageF last;
            for (int f = 0; f < total; ++f) {
                r.frameIndex = std::uint32_t(f);
                const Pose pose = poseAt(f);
                const engine::ImageF image = frame(pose, r);
                json row = {{"kind", "temporal_path"},      {"scene", scene},
                            {"size", {o.size.x, o.size.y}}, {"path", name},
                            {"mode", slc::toString(mode)},  {"frame", f},
                            {"moving", f >= o.stillFrames}, {"commit", o.commit}};
                if (f > 0) row["change"] = errorsOf(image, last).mad;
                // The truth at every moving frame's position; the still frames share the first.
                const StudyErrors e = errorsOf(image, truth(scene, pose));
                row["mad"] = e.mad;
                row["relmse"] = e.relMse;
                rows.push_back(std::move(row));
                last = image;
            }
        }
    }
};

}  // namespace

int runTemporalStudy(const TemporalOptions& o) {
    try {
        if (o.results.empty()) throw std::runtime_error("--temporal needs --results FILE.jsonl");
        Study study{o,  fs::path(o.cache.empty() ? fs::path(o.results).parent_path() / "cache" : fs::path(o.cache)),
                    {}, {},
                    {}, {}};
        fs::create_directories(study.cache);
        study.context = engine::createContext({o.backend, 0, 0, false, nullptr});
        study.renderer = std::make_unique<engine::Renderer>(study.context->procAddress(), slc::TimingClock::Auto);
        for (const std::string& scene : o.scenes) {
            const engine::Scene built = engine::loadScene(scene);
            study.renderer->setScene(built);
            const Pose still{built.camera, built.light};
            study.staticViews(scene, still);
            study.path(scene, still, "light");
            study.path(scene, still, "camera");
        }
        std::string text;
        for (const json& row : study.rows) text += row.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
        engine::writeOutputFile(o.results, text);
        std::cerr << "slc_bench: " << study.rows.size() << " temporal rows in " << o.results << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "slc_bench: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace slcbench
