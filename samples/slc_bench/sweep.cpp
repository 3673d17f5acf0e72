#include "sweep.h"

#include "io/output_files.h"
#include "io/image_io.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <tuple>

#ifndef SLC_BUILD_TYPE
#define SLC_BUILD_TYPE "unknown"
#endif

namespace slcbench {

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

// Whether a method tests a bound (and a tile), and whether it has a roulette (δ): the module's traits.
bool bounded(slc::Method m) { return slc::methodTraits(m).culls; }
bool hasDelta(slc::Method m) { return slc::methodTraits(m).roulette; }

// What one renderer holds fixed: its G-buffer, RSM and VPL buffers.
struct Group {
    std::string scene;
    glm::ivec2 size{0};
    int sites = 0;
    float roughnessScale = 1.0f;
    std::unique_ptr<engine::Renderer> renderer;
    std::map<int, engine::ImageF> referenceE, referenceFinal;  // per K; K = 1 is (a′)'s target
    std::map<int, std::string> referenceEPath, referenceFinalPath;
    bool allTargets = false;  // some configuration of the group gets (a′) and (b): the K = 1 reference and
                              // the converged image are made for it
    const engine::ImageF* convergedE = nullptr;
    const engine::ImageF* convergedFinal = nullptr;
    std::string convergedEPath, convergedFinalPath;
};

struct Config {
    std::size_t group = 0;
    bool defaultDelta = false;  // swept as 0: the module's default
    bool defaultTile = false;
    ErrorTargets errors = ErrorTargets::All;
    engine::RenderSettings settings;
    std::string id, name;
    std::vector<engine::FrameTimes> frames;
    json row;
};

std::string sizeName(glm::ivec2 s) { return std::to_string(s.x) + "x" + std::to_string(s.y); }

std::string cpuName() {
    std::ifstream in("/proc/cpuinfo");
    for (std::string line; std::getline(in, line);)
        if (line.rfind("model name", 0) == 0) {
            const std::size_t colon = line.find(':');
            if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
        }
    return "unknown";
}

// A file name from a scene argument: a built-in name, or a path's stem.
std::string sceneStem(const std::string& scene) {
    const fs::path p(scene);
    return p.has_extension() ? p.stem().string() : scene;
}

std::size_t robustExcluded(std::size_t pixels) { return std::size_t(std::ceil(kRobustShare * double(pixels))); }

}  // namespace

double meanAbsoluteError(const engine::ImageF& image, const engine::ImageF& target) {
    double absolute = 0.0, total = 0.0;
    for (std::size_t i = 0; i < target.pixels.size(); ++i) {
        absolute += std::abs(double(image.pixels[i]) - target.pixels[i]);
        total += std::abs(double(target.pixels[i]));
    }
    return total > 0.0 ? absolute / total : 0.0;
}
Errors compare(const engine::ImageF& image, const engine::ImageF& target) {
    const std::size_t pixels = std::size_t(target.width) * std::size_t(target.height);
    double mean = 0.0;
    for (float v : target.pixels) mean += v;
    mean /= double(target.pixels.size());
    const double epsilon = (kRelMseEpsilonShare * mean) * (kRelMseEpsilonShare * mean);
    std::vector<std::pair<double, double>> perPixel(pixels);  // squared error, relative squared error
    for (std::size_t i = 0; i < pixels; ++i)
        for (std::size_t c = 0; c < 3; ++c) {
            const double r = target.pixels[i * 3 + c], d = double(image.pixels[i * 3 + c]) - r;
            perPixel[i].first += d * d;
            perPixel[i].second += epsilon > 0.0 ? d * d / (r * r + epsilon) : 0.0;
        }
    Errors e;
    double total = 0, relTotal = 0;
    for (const auto& [sq, rel] : perPixel) total += sq, relTotal += rel;
    const std::size_t excluded = std::min(robustExcluded(pixels), pixels - 1);
    // The worst pixels by squared error (for RMSE) and by relative squared error (for relMSE).
    std::vector<double> sq(pixels), rel(pixels);
    for (std::size_t i = 0; i < pixels; ++i) sq[i] = perPixel[i].first, rel[i] = perPixel[i].second;
    auto worstSum = [excluded](std::vector<double>& v) {
        std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(excluded), v.end(), std::greater<double>());
        double s = 0;
        for (std::size_t i = 0; i < excluded; ++i) s += v[i];
        return s;
    };
    const double worst = worstSum(sq), relWorst = worstSum(rel);
    const double n = double(pixels * 3), kept = double((pixels - excluded) * 3);
    e.rmse = std::sqrt(total / n);
    e.relMse = relTotal / n;
    e.rmseRobust = std::sqrt(std::max(0.0, total - worst) / kept);
    e.relMseRobust = std::max(0.0, relTotal - relWorst) / kept;
    e.worstShare = total > 0.0 ? worst / total : 0.0;
    return e;
}

namespace {

void put(json& row, const std::string& prefix, const Errors& e) {
    row[prefix + "_rmse"] = e.rmse;
    row[prefix + "_relmse"] = e.relMse;
    row[prefix + "_rmse_robust"] = e.rmseRobust;
    row[prefix + "_relmse_robust"] = e.relMseRobust;
    row[prefix + "_worst_share"] = e.worstShare;
}

// Where the error sits: log10 of each pixel's squared error (max-pooled down to at most kErrorMapWidth
// pixels wide, so that single-pixel spikes stay visible), from 1e-4 × its mean (black) to 1e4 × (white).
constexpr int kErrorMapWidth = 240;
void writeErrorMap(const std::string& path, const engine::ImageF& image, const engine::ImageF& target) {
    const int f = std::max(1, (target.width + kErrorMapWidth - 1) / kErrorMapWidth);
    const int w = (target.width + f - 1) / f, h = (target.height + f - 1) / f;
    std::vector<double> pooled(std::size_t(w) * std::size_t(h), 0.0);
    double mean = 0.0;
    for (int y = 0; y < target.height; ++y)
        for (int x = 0; x < target.width; ++x) {
            double sq = 0;
            for (int c = 0; c < 3; ++c) {
                const double d = double(image.at(x, y, c)) - target.at(x, y, c);
                sq += d * d;
            }
            mean += sq;
            double& p = pooled[std::size_t(y / f) * std::size_t(w) + std::size_t(x / f)];
            p = std::max(p, sq);
        }
    mean /= double(target.width) * target.height;
    std::vector<unsigned char> rgba(pooled.size() * 4, 255);
    for (std::size_t i = 0; i < pooled.size(); ++i) {
        const double t =
            mean > 0.0 && pooled[i] > 0.0 ? std::clamp((std::log10(pooled[i] / mean) + 4.0) / 8.0, 0.0, 1.0) : 0.0;
        // black → red → yellow → white
        rgba[i * 4 + 0] = (unsigned char)(255.0 * std::min(1.0, 3.0 * t));
        rgba[i * 4 + 1] = (unsigned char)(255.0 * std::clamp(3.0 * t - 1.0, 0.0, 1.0));
        rgba[i * 4 + 2] = (unsigned char)(255.0 * std::clamp(3.0 * t - 2.0, 0.0, 1.0));
    }
    engine::writePng(path, w, h, rgba);
}

engine::ImageF rgbOf(const engine::ImageF& file, const std::string& path) {
    engine::ImageF rgb;
    rgb.width = file.width, rgb.height = file.height, rgb.channels = 3, rgb.channelNames = {"R", "G", "B"};
    int index[3] = {engine::channelIndex(file, "R"), engine::channelIndex(file, "G"), engine::channelIndex(file, "B")};
    for (int i : index)
        if (i < 0) throw std::runtime_error(path + ": no R, G and B channels");
    rgb.pixels.resize(std::size_t(file.width) * std::size_t(file.height) * 3);
    for (std::size_t p = 0; p < rgb.pixels.size() / 3; ++p)
        for (int c = 0; c < 3; ++c)
            rgb.pixels[p * 3 + std::size_t(c)] = file.pixels[p * std::size_t(file.channels) + std::size_t(index[c])];
    return rgb;
}

// What a cached target's file name says about its scene: a built-in's name, or a file's stem with a hash of
// its absolute path, size and modification time (an edited file is not matched to an old target).
std::string sceneKey(const std::string& scene) {
    const fs::path p(scene);
    if (!p.has_extension()) return scene;
    std::error_code ec;
    const fs::path absolute = fs::absolute(p, ec);
    std::ostringstream identity;
    identity << absolute.string() << "|" << fs::file_size(p, ec) << "|"
             << fs::last_write_time(p, ec).time_since_epoch().count();
    std::ostringstream key;
    key << p.stem().string() << "-" << std::hex << std::hash<std::string>{}(identity.str());
    return key.str();
}

// A target of `size` from the cache, or rendered and written there: E and the final image. A cached file
// that is damaged or of another size is rendered again (and the log says why), never trusted.
std::pair<engine::ImageF, engine::ImageF> cachedTarget(
    const std::string& ePath, const std::string& finalPath, glm::ivec2 size,
    const std::function<std::pair<engine::ImageF, engine::ImageF>()>& render) {
    if (fs::exists(ePath) && fs::exists(finalPath)) {
        std::pair<engine::ImageF, engine::ImageF> images;
        std::string why = cachedImageProblem(ePath, size, images.first);
        if (why.empty()) why = cachedImageProblem(finalPath, size, images.second);
        if (why.empty()) return images;
        std::cerr << "\n  cached target " << ePath << ": " << why << "; rendering it again\n";
    }
    auto images = render();
    engine::writeExr(ePath, images.first);
    engine::writeExr(finalPath, images.second);
    return images;
}

// The image's mean over pixels and channels, minus the target's.
double meanDifference(const engine::ImageF& image, const engine::ImageF& target) {
    double s = 0.0;
    for (std::size_t i = 0; i < target.pixels.size(); ++i) s += double(image.pixels[i]) - target.pixels[i];
    return s / double(target.pixels.size());
}
double meanOf(const engine::ImageF& image) {
    double s = 0.0;
    for (float v : image.pixels) s += v;
    return s / double(image.pixels.size());
}

// A frame's expected cost, for the ETA: pixels × the VPLs evaluated per pixel (every VPL of a class for
// `nocull` and `reference`, at most kCulledEvaluationsGuess for a culling method: 2 to 100 are measured
// here), plus one per pixel for the rest of the frame. A guide, not a model.
constexpr double kCulledEvaluationsGuess = 64.0;
double frameCost(glm::ivec2 size, int sites, int k, slc::Method method) {
    const double perPixel = double(sites) / double(k * k);
    const bool everyVpl = !slc::methodTraits(method).culls;
    return double(size.x) * double(size.y) *
           (1.0 + (everyVpl ? perPixel : std::min(perPixel, kCulledEvaluationsGuess)));
}

// Progress and ETA on stderr, by the expected cost of the frames done and to do (frameCost). step()
// announces the frame about to render; the one before it is then done.
class Progress {
public:
    explicit Progress(double total) : mTotal(std::max(total, 1.0)), mStart(Clock::now()) {}
    void step(const std::string& label, double cost) {
        mDone += mPending;
        mPending = cost;
        const double elapsed = std::chrono::duration<double>(Clock::now() - mStart).count();
        const double share = std::min(mDone / mTotal, 1.0);
        const int eta = share > 0.0 ? int(elapsed / share * (1.0 - share)) : 0;
        constexpr int kWidth = 30;
        const int filled = int(double(kWidth) * share);
        std::ostringstream line;
        line << "\r  [" << std::string(std::size_t(filled), '#') << std::string(std::size_t(kWidth - filled), '.')
             << "] " << int(100.0 * share) << " %, ETA "
             << (share > 0.0
                     ? std::to_string(eta / 60) + "m" + (eta % 60 < 10 ? "0" : "") + std::to_string(eta % 60) + "s"
                     : std::string("?"))
             << "  " << label.substr(0, 60) << std::string(60 - std::min<std::size_t>(60, label.size()), ' ');
        std::cerr << line.str() << std::flush;
    }
    void done() { std::cerr << "\n"; }

private:
    using Clock = std::chrono::steady_clock;
    double mTotal, mDone = 0.0, mPending = 0.0;
    Clock::time_point mStart;
};

std::string relativeTo(const fs::path& file, const fs::path& base) { return fs::relative(file, base).generic_string(); }

// What the steps of one sweep share: the options, the folders, the GL context, the scenes, the groups with
// their renderers and targets, the configurations with their rows, and the progress line.
struct Sweep {
    explicit Sweep(const SweepOptions& options) : o(options) {}
    const SweepOptions& o;
    fs::path base, images, errorMaps, cache;
    std::unique_ptr<engine::GlContext> context;
    slc::TimingClock clock = slc::TimingClock::Auto;
    json machine;
    std::map<std::string, engine::Scene> scenes;
    std::vector<Group> groups;
    std::vector<Config> configs;
    std::set<std::pair<std::size_t, int>> referenceKs;  // (group, K) of every `reference` target
    // The converged images (E, final) by cache key; the groups point into it.
    std::map<std::string, std::pair<engine::ImageF, engine::ImageF>> converged;
    std::unique_ptr<Progress> progress;

    double configCost(const Config& c) const {
        return frameCost(c.settings.size, c.settings.slc.vplSites, c.settings.slc.interleave, c.settings.slc.method);
    }
};

// 1. The configurations: every combination of the axes, validated before any GL, one renderer group per
// (scene, size, sites, roughness). Empty, or why a configuration is invalid.
std::string expand(const SweepOptions& o, std::vector<Group>& groups, std::vector<Config>& configs) {
    std::set<std::string> seen;
    for (const std::string& scene : o.scenes)
        for (glm::ivec2 size : o.sizes)
            for (int sites : o.sites)
                for (float roughness : o.roughnessScales) {
                    Group g;
                    g.scene = scene, g.size = size, g.sites = sites, g.roughnessScale = roughness;
                    groups.push_back(std::move(g));
                    for (slc::Method method : o.methods)
                        for (slc::Bound bound : o.bounds)
                            for (float delta : o.deltas)
                                for (int k : o.interleaves)
                                    for (int tile : o.tiles)
                                        for (bool filter : o.filters)
                                            for (bool flat : o.flatCulling)
                                                for (float minDistance : o.minDistances) {
                                                    Config c;
                                                    c.group = groups.size() - 1;
                                                    c.defaultDelta = delta == 0.0f && hasDelta(method);
                                                    c.defaultTile = tile == 0 && bounded(method);
                                                    c.errors = o.errorsUpToSites > 0 && sites > o.errorsUpToSites
                                                                   ? ErrorTargets::None
                                                                   : o.errors;
                                                    engine::RenderSettings& s = c.settings;
                                                    s.size = size;
                                                    s.roughnessScale = roughness;
                                                    s.slc.method = method;
                                                    s.slc.bound = bounded(method) ? bound : slc::Bound::Ellipsoid;
                                                    s.slc.delta = hasDelta(method) ? delta : 0.0f;
                                                    s.slc.vplSites = sites;
                                                    s.slc.interleave = k;
                                                    s.slc.tile = bounded(method) ? tile : 0;
                                                    s.slc.filter = filter;
                                                    s.slc.flatCulling = method == slc::Method::Tiled && flat;
                                                    s.slc.minDistance = minDistance;
                                                    if (std::string why = slc::validate(s.slc); !why.empty())
                                                        return why;
                                                    s.slc = slc::resolveDefaults(s.slc);
                                                    std::ostringstream name;
                                                    name << sceneStem(scene) << "/" << sizeName(size)
                                                         << "/sites:" << sites;
                                                    if (roughness != 1.0f) name << "/roughness:" << roughness;
                                                    name << "/" << slc::toString(method);
                                                    if (bounded(method))
                                                        name << "/" << slc::toString(s.slc.bound)
                                                             << "/tile:" << s.slc.tile;
                                                    if (method == slc::Method::Tiled)
                                                        name << (s.slc.flatCulling ? "/flat" : "/hierarchical");
                                                    if (hasDelta(method)) name << "/delta:" << s.slc.delta;
                                                    name << "/K:" << k << "/filter:" << (filter ? "on" : "off");
                                                    if (minDistance > 0.0f) name << "/min-distance:" << minDistance;
                                                    c.name = name.str();
                                                    if (!seen.insert(c.name).second)
                                                        continue;  // an axis this method ignores
                                                    if (c.errors == ErrorTargets::All) groups.back().allTargets = true;
                                                    configs.push_back(std::move(c));
                                                }
                }
    return {};
}

// 2. The targets each configuration needs, and the expected cost of the whole sweep (frameCost).
double planTargets(Sweep& w) {
    for (const Config& c : w.configs) {
        if (c.errors == ErrorTargets::None) continue;
        w.referenceKs.insert({c.group, c.settings.slc.interleave});
        if (c.errors == ErrorTargets::All) w.referenceKs.insert({c.group, 1});
    }
    double cost = 0.0;
    std::set<std::tuple<std::string, int, int, float>> convergedImages;  // scene, size, roughness
    for (const Group& g : w.groups)
        if (g.allTargets && convergedImages.insert({g.scene, g.size.x, g.size.y, g.roughnessScale}).second)
            cost += frameCost(g.size, w.o.convergedSites, 1, slc::Method::Reference);
    for (const auto& [group, k] : w.referenceKs)
        cost += frameCost(w.groups[group].size, w.groups[group].sites, k, slc::Method::Reference);
    for (const Config& c : w.configs) {
        const int biasFrames = hasDelta(c.settings.slc.method) ? w.o.biasSeeds : 0;
        cost += double(w.o.frames + 1 + (c.errors != ErrorTargets::None ? 1 + biasFrames : 0)) * w.configCost(c);
    }
    return cost;
}

// 3. The targets: the converged image per (scene, size, roughness) and `reference` at each K, cached by
// everything they depend on.
void renderTargets(Sweep& w) {
    for (Group& g : w.groups) {
        if (!g.allTargets) continue;
        std::ostringstream key;
        key << "converged-" << sceneKey(g.scene) << "-" << sizeName(g.size) << "-roughness" << g.roughnessScale
            << "-sites" << w.o.convergedSites << "-rsm" << w.o.convergedRsmSize << "-" << w.o.commit;
        g.convergedEPath = (w.cache / (key.str() + "-E.exr")).string();
        g.convergedFinalPath = (w.cache / (key.str() + "-final.exr")).string();
        if (!w.converged.count(key.str())) {
            w.progress->step("converged image, " + sceneStem(g.scene) + " " + sizeName(g.size),
                             frameCost(g.size, w.o.convergedSites, 1, slc::Method::Reference));
            std::cerr << "\n  converged image: " << sceneStem(g.scene) << " " << sizeName(g.size)
                      << ", reference, K = 1, " << w.o.convergedSites << " sites, " << w.o.convergedRsmSize
                      << "² RSM (cached in " << w.cache.string() << ")\n";
            w.converged[key.str()] = cachedTarget(g.convergedEPath, g.convergedFinalPath, g.size, [&] {
                engine::Renderer renderer(w.context->procAddress(), w.clock);
                renderer.setScene(w.scenes.at(g.scene));
                engine::RenderSettings s;
                s.size = g.size;
                s.roughnessScale = g.roughnessScale;
                s.rsmSize = w.o.convergedRsmSize;
                s.slc.method = slc::Method::Reference;
                s.slc.vplSites = w.o.convergedSites;
                s.slc.interleave = 1;
                s.slc.filter = false;
                s.slc.glossyVpls = slc::GlossyVpls::Point;  // the limit both kinds of glossy VPL converge to
                if (std::string why = slc::validate(s.slc); !why.empty()) throw std::invalid_argument(why);
                renderer.render(s);
                return std::make_pair(renderer.readIrradiance(), renderer.readRadiance());
            });
        }
        g.convergedE = &w.converged[key.str()].first;
        g.convergedFinal = &w.converged[key.str()].second;
    }
    for (const auto& [group, k] : w.referenceKs) {
        Group& g = w.groups[group];
        engine::RenderSettings s;
        s.size = g.size;
        s.roughnessScale = g.roughnessScale;
        s.slc.method = slc::Method::Reference;
        s.slc.vplSites = g.sites;
        s.slc.interleave = k;
        s.slc.filter = false;
        w.progress->step("reference, K = " + std::to_string(k) + ", " + sceneStem(g.scene) + " " + sizeName(g.size) +
                             ", " + std::to_string(g.sites) + " sites",
                         frameCost(g.size, g.sites, k, slc::Method::Reference));
        // Cached like the converged image: sweeps of one run share their references.
        std::ostringstream stem;
        stem << "reference-" << sceneKey(g.scene) << "-" << sizeName(g.size) << "-roughness" << g.roughnessScale
             << "-sites" << g.sites << "-K" << k << "-" << w.o.commit;
        g.referenceEPath[k] = (w.cache / (stem.str() + "-E.exr")).string();
        g.referenceFinalPath[k] = (w.cache / (stem.str() + "-final.exr")).string();
        std::tie(g.referenceE[k], g.referenceFinal[k]) =
            cachedTarget(g.referenceEPath[k], g.referenceFinalPath[k], g.size, [&] {
                g.renderer->render(s);
                return std::make_pair(g.renderer->readIrradiance(), g.renderer->readRadiance());
            });
    }
}

// A configuration's row before its errors and times: what it is, its machine-independent axes, its counters.
json describe(const Sweep& w, const Config& c, const slc::FrameStats& counted) {
    const Group& g = w.groups[c.group];
    const int k = c.settings.slc.interleave;
    const slc::KindCounters &gl = counted.glossy, &di = counted.diffuse;
    return {{"id", c.id},
            {"name", c.name},
            {"tag", w.o.tag},
            {"scene", g.scene},
            {"size", {g.size.x, g.size.y}},
            {"pixels", g.size.x * g.size.y},
            {"sites", g.sites},
            {"method", slc::toString(c.settings.slc.method)},
            {"bound", bounded(c.settings.slc.method) ? json(slc::toString(c.settings.slc.bound)) : json(nullptr)},
            {"delta", hasDelta(c.settings.slc.method) ? json(c.settings.slc.delta) : json(nullptr)},
            {"default_delta", c.defaultDelta},
            {"default_tile", c.defaultTile},
            {"interleave", k},
            {"tile", bounded(c.settings.slc.method) ? json(c.settings.slc.tile) : json(nullptr)},
            {"filter", c.settings.slc.filter},
            {"cull_mode", c.settings.slc.method == slc::Method::Tiled
                              ? json(c.settings.slc.flatCulling ? "flat" : "hierarchical")
                              : json(nullptr)},
            {"roughness_scale", g.roughnessScale},
            {"min_distance", c.settings.slc.minDistance},
            {"rsm_size", engine::resolvedRsmSize(c.settings)},
            {"frames", w.o.frames},
            {"errors", c.errors != ErrorTargets::None},
            {"error_targets", c.errors == ErrorTargets::All        ? json{"a", "a1", "b"}
                              : c.errors == ErrorTargets::AAndBias ? json{"a"}
                                                                   : json::array()},
            {"positives", gl.positives + di.positives},
            {"true_positives", gl.truePositives + di.truePositives},
            {"false_positives", gl.falsePositives + di.falsePositives},
            {"evaluations", gl.evaluations + di.evaluations},
            {"glossy_positives", gl.positives},
            {"glossy_true_positives", gl.truePositives},
            {"glossy_false_positives", gl.falsePositives},
            {"glossy_evaluations", gl.evaluations},
            {"diffuse_positives", di.positives},
            {"diffuse_true_positives", di.truePositives},
            {"diffuse_false_positives", di.falsePositives},
            {"diffuse_evaluations", di.evaluations},
            {"glossy_vpls", counted.glossyVpls},
            {"diffuse_vpls", counted.diffuseVpls}};
}

// 4. Per configuration, untimed: counters, images, errors against the targets, the bias over seeds.
void measureErrors(Sweep& w) {
    for (std::size_t i = 0; i < w.configs.size(); ++i) {
        Config& c = w.configs[i];
        Group& g = w.groups[c.group];
        engine::Renderer& r = *g.renderer;
        const int k = c.settings.slc.interleave;
        std::ostringstream id;
        id << w.o.tag << "-c" << (i < 10 ? "00" : i < 100 ? "0" : "") << i;
        c.id = id.str();
        engine::RenderSettings s = c.settings;
        s.slc.counters = true;
        w.progress->step(c.name, w.configCost(c));
        r.render(s);
        const slc::FrameStats counted = r.slc().stats();
        json& row = c.row;
        row = describe(w, c, counted);
        row.update(w.machine);
        if (c.errors == ErrorTargets::None) continue;
        const engine::ImageF outE = r.readIrradiance(), outFinal = r.readRadiance();
        s.slc.counters = false;
        s.slc.filter = false;
        w.progress->step(c.name + " (unfiltered)", w.configCost(c));
        r.render(s);
        const engine::ImageF rawE = r.readIrradiance(), rawFinal = r.readRadiance();
        std::vector<double> bias;
        // `reference` has no roulette: its seeds change nothing, its bias is 0 by construction.
        const int biasSeeds = hasDelta(c.settings.slc.method) ? w.o.biasSeeds : 0;
        for (int seed = 0; seed < biasSeeds; ++seed) {
            s.slc.seed = std::uint32_t(seed + 1);
            w.progress->step(c.name + " (seed " + std::to_string(seed + 1) + ")", w.configCost(c));
            r.render(s);
            bias.push_back(meanDifference(r.readIrradiance(), g.referenceE.at(k)));
        }
        if (bias.empty()) bias = {meanDifference(rawE, g.referenceE.at(k))};
        double biasMean = 0, biasVar = 0;
        for (double b : bias) biasMean += b / double(bias.size());
        for (double b : bias)
            biasVar += (b - biasMean) * (b - biasMean) / double(std::max<std::size_t>(1, bias.size() - 1));

        const fs::path ePath = w.images / (c.id + "-E.exr"), finalPath = w.images / (c.id + "-final.exr");
        engine::writeExr(ePath.string(), outE);
        engine::writeExr(finalPath.string(), outFinal);
        // (a)'s images: the unfiltered frame (the output itself when the filter is off).
        fs::path rawEPath = ePath, rawFinalPath = finalPath;
        if (c.settings.slc.filter) {
            rawEPath = w.images / (c.id + "-unfiltered-E.exr");
            rawFinalPath = w.images / (c.id + "-unfiltered-final.exr");
            engine::writeExr(rawEPath.string(), rawE);
            engine::writeExr(rawFinalPath.string(), rawFinal);
        }
        const bool all = c.errors == ErrorTargets::All;
        // Where (b)'s error sits, or (a)'s where (b) is not computed.
        const fs::path mapPath = w.errorMaps / (c.id + ".png");
        if (all) writeErrorMap(mapPath.string(), outE, *g.convergedE);
        else
            writeErrorMap(mapPath.string(), rawE, g.referenceE.at(k));

        row.update(
            json{{"relmse_epsilon_share", kRelMseEpsilonShare},
                 {"robust_share", kRobustShare},
                 {"robust_excluded_pixels", robustExcluded(std::size_t(g.size.x) * std::size_t(g.size.y))},
                 {"bias_seeds", biasSeeds},
                 {"bias_E", biasMean},
                 {"bias_E_stderr", std::sqrt(biasVar / double(std::max<std::size_t>(1, bias.size())))},
                 {"bias_E_relative", meanOf(g.referenceE.at(k)) > 0.0 ? biasMean / meanOf(g.referenceE.at(k)) : 0.0},
                 {"image_E", relativeTo(ePath, w.base)},
                 {"image_final", relativeTo(finalPath, w.base)},
                 {"image_unfiltered_E", relativeTo(rawEPath, w.base)},
                 {"image_unfiltered_final", relativeTo(rawFinalPath, w.base)},
                 {"image_a_E", relativeTo(g.referenceEPath.at(k), w.base)},
                 {"image_a_final", relativeTo(g.referenceFinalPath.at(k), w.base)},
                 {"error_map", relativeTo(mapPath, w.base)},
                 {"error_map_target", all ? "b" : "a"}});
        put(row, "err_a_E", compare(rawE, g.referenceE.at(k)));
        put(row, "err_a_final", compare(rawFinal, g.referenceFinal.at(k)));
        if (!all) continue;
        row.update(json{{"image_a1_E", relativeTo(g.referenceEPath.at(1), w.base)},
                        {"image_a1_final", relativeTo(g.referenceFinalPath.at(1), w.base)},
                        {"image_b_E", relativeTo(g.convergedEPath, w.base)},
                        {"image_b_final", relativeTo(g.convergedFinalPath, w.base)},
                        {"converged_sites", w.o.convergedSites},
                        {"converged_rsm_size", w.o.convergedRsmSize}});
        put(row, "err_a1_E", compare(outE, g.referenceE.at(1)));
        put(row, "err_a1_final", compare(outFinal, g.referenceFinal.at(1)));
        put(row, "err_b_E", compare(outE, *g.convergedE));
        put(row, "err_b_final", compare(outFinal, *g.convergedFinal));
    }
}

// 5. The timed frames, interleaved over the configurations.
void timeFrames(Sweep& w) {
    for (int frame = 0; frame < w.o.frames; ++frame)
        for (Config& c : w.configs) {
            engine::Renderer& r = *w.groups[c.group].renderer;
            r.invalidateLight();
            w.progress->step(c.name + " (timed)", w.configCost(c));
            c.frames.push_back(r.render(c.settings));
        }
}

// 6. The rows: each configuration's passes (median, min, max) joined to its row, one JSON line each.
std::string resultRows(Sweep& w) {
    std::ostringstream lines;
    for (Config& c : w.configs) {
        std::map<std::string, std::vector<double>> passes;
        std::vector<double> total, module, cull;
        for (const engine::FrameTimes& f : c.frames) {
            double m = 0, cu = 0;
            for (const slc::PassTime& p : f.passes) {
                passes[p.name].push_back(p.ms);
                if (p.name == "vpl_generation" || p.name == "cull_shade" || p.name == "filter") m += p.ms;
                // cull_shade's parts other than shading: depth, bounds, coarse, cull, refine, assign
                if (p.name.rfind("cull_shade.", 0) == 0 && p.name != "cull_shade.shade") cu += p.ms;
            }
            total.push_back(f.totalMs);
            module.push_back(m);
            cull.push_back(cu);
        }
        json passJson = json::object();
        for (const auto& [name, ms] : passes)
            passJson[name] = {{"median", engine::median(ms)},
                              {"min", *std::min_element(ms.begin(), ms.end())},
                              {"max", *std::max_element(ms.begin(), ms.end())}};
        auto med = [&](const char* name) { return passes.count(name) ? engine::median(passes[name]) : 0.0; };
        c.row["passes"] = passJson;
        c.row["frame_ms"] = engine::median(total);
        c.row["module_ms"] = engine::median(module);
        c.row["module_ms_min"] = *std::min_element(module.begin(), module.end());
        c.row["module_ms_max"] = *std::max_element(module.begin(), module.end());
        c.row["cull_shade_ms"] = med("cull_shade");
        c.row["cull_ms"] = engine::median(cull);
        c.row["shade_ms"] = med("cull_shade.shade");
        c.row["vpl_generation_ms"] = med("vpl_generation");
        c.row["filter_ms"] = med("filter");
        lines << c.row.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
    }
    return lines.str();
}

// The errors at a glance on stderr (n/a: a target the configuration does not get).
void printErrorTable(const Sweep& w) {
    bool header = false;
    for (const Config& c : w.configs) {
        if (c.errors == ErrorTargets::None) continue;
        if (!header) {
            std::cerr
                << "\n| configuration | module ms | positives / px | (a) E relMSE | (a') E relMSE | (b) E relMSE | (b) robust | bias / stderr |\n"
                   "|---|---|---|---|---|---|---|---|\n";
            header = true;
        }
        const json& r = c.row;
        std::ostringstream line;
        line.precision(3);
        auto field = [&](const char* name) {
            std::ostringstream v;
            v.precision(3);
            if (r.contains(name)) v << r[name].get<double>();
            else
                v << "n/a";
            return v.str();
        };
        const double stderr_ = r["bias_E_stderr"].get<double>();
        line << "| " << c.name << " | " << r["module_ms"].get<double>() << " | " << r["positives"].get<double>()
             << " | " << field("err_a_E_relmse") << " | " << field("err_a1_E_relmse") << " | "
             << field("err_b_E_relmse") << " | " << field("err_b_E_relmse_robust") << " | "
             << (stderr_ > 0.0 ? r["bias_E"].get<double>() / stderr_ : 0.0) << " |\n";
        std::cerr << line.str();
    }
}

}  // namespace

std::string cachedImageProblem(const std::string& path, glm::ivec2 size, engine::ImageF& out) {
    try {
        out = rgbOf(engine::readExr(path), path);
    } catch (const std::exception& e) {
        return e.what();
    }
    if (out.width != size.x || out.height != size.y)
        return std::to_string(out.width) + "x" + std::to_string(out.height) + " instead of " + sizeName(size);
    for (float v : out.pixels)
        if (!std::isfinite(v)) return "a value that is not finite";
    return {};
}

int runSweep(const SweepOptions& o) {
    if (o.results.empty()) {
        std::cerr << "slc_bench: --sweep needs --results FILE.jsonl\n";
        return 2;
    }
    Sweep w(o);
    if (std::string why = expand(o, w.groups, w.configs); !why.empty()) {
        std::cerr << "slc_bench: --sweep: " << why << "\n";
        return 2;
    }
    const fs::path resultsPath = fs::absolute(o.results);
    w.base = resultsPath.parent_path();
    const fs::path out = o.out.empty() ? w.base : fs::absolute(o.out);
    w.images = out / "images";
    w.errorMaps = out / "errors";
    w.cache = o.cache.empty() ? out / "cache" : fs::absolute(o.cache);
    try {
        for (const fs::path& dir : {w.base, w.images, w.errorMaps, w.cache}) fs::create_directories(dir);
        w.context = engine::createContext({o.backend, 0, 0, false, nullptr});
        w.clock = slc::resolveTimingClock(slc::TimingClock::Auto, w.context->renderer());
        const char* glVersion = reinterpret_cast<const char*>(glGetString(GL_VERSION));
        w.machine = {{"gl_renderer", w.context->renderer()},
                     {"gl_version", glVersion ? glVersion : "unknown"},
                     {"cpu", cpuName()},
                     {"timing_clock", slc::toString(w.clock)},
                     {"build_type", SLC_BUILD_TYPE},
                     {"commit", o.commit}};
        std::cerr << "slc_bench --sweep: " << w.configs.size() << " configurations on " << w.context->renderer() << " ("
                  << slc::toString(w.clock) << " clock), " << o.frames << " timed frames each, interleaved\n";
        for (const std::string& scene : o.scenes) w.scenes.emplace(scene, engine::loadScene(scene));
        for (Group& g : w.groups) {
            g.renderer = std::make_unique<engine::Renderer>(w.context->procAddress(), w.clock);
            g.renderer->setScene(w.scenes.at(g.scene));
        }
        w.progress = std::make_unique<Progress>(planTargets(w));
        renderTargets(w);
        measureErrors(w);
        timeFrames(w);
        w.progress->done();
        engine::writeOutputFile(resultsPath.string(), resultRows(w));
        printErrorTable(w);
        std::cerr << "slc_bench: wrote " << resultsPath.string() << " (" << w.configs.size() << " rows)\n";
        return 0;
    } catch (const std::invalid_argument& e) {
        std::cerr << "\nslc_bench: --sweep: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "\nslc_bench: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace slcbench
