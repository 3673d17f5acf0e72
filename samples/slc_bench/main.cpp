// slc_bench: run time of the SLC methods (Google Benchmark), with the culling counters and the image error
// beside each time, all measured in one process on one machine.
//
//   slc_bench [--scene room|caustic|diffuse] [--size WxH] [--vpls N] [--interleave K] [--vpl-kinds K]
//             [--delta D | --deltas D1,D2,...] [--frames N] [--methods tiled,nocull,...]
//             [--bounds sphere,tight-sphere,ellipsoid] [--pixel-tests on|off] [--cull hierarchical|flat]
//             [--tile-lists sub-tiles|halfz] [--reference] [--glossy-receivers on|off]
//             [--receiver-roulette on|off] [--filter on|off] [--visibility off|exact|rays]
//             [--visibility-rays T] [--backend B]
//             [Google Benchmark flags, e.g. --benchmark_format=json]
//   slc_bench --scaling [--scenes room,caustic] [--sites 4096,16384,...] [--culls hierarchical,flat]
//             [--size WxH] [--interleave K] [--frames N] [--results FILE.jsonl] [--backend B]
//   slc_bench --sweep --results FILE.jsonl [--scenes S1,S2 (built-in or .gltf/.glb)] [--sizes WxH,...]
//             [--sites N,...] [--roughness-scales R,...] [--methods ...] [--bounds ...] [--deltas D,...]
//             [--interleaves K,...] [--tiles T,...] [--filters on,off] [--culls ...] [--min-distances L,...]
//             [--frames N] [--bias-seeds S] [--errors on|a|off] [--errors-up-to-sites N] [--converged-sites N]
//             [--converged-rsm-size N]
//             [--out DIR] [--cache DIR] [--tag NAME] [--commit C] [--backend B]
//   slc_bench --temporal --results FILE.jsonl [--scenes S1,...] [--size WxH] [--study-frames 1,4,16,64]
//             [--vpl-sets N] [--truth-sets N] [--truth-sites N] [--cache DIR] [--commit C] [--backend B]
//   slc_bench --visibility-curve --results FILE.jsonl [--scenes S1,...] [--size WxH] [--thresholds T1,...]
//             [--vpl-sets N] [--accumulated-frames N] [--truth-sets N] [--cache DIR] [--commit C] [--backend B]
//
// --visibility-curve (visibility.h): shadow rays' cost against their error to the visible truth, `off`,
// `rays` at each threshold τ and `exact`.
// --temporal (temporal.h): temporal accumulation against a converged truth (the mean of many VPL sets):
// error against frames for still views, flicker and per-frame error on a light path and a camera path.
//
// --sweep (sweep.h): run time against error over the product of the lists, interleaved, with the errors
// (a), (a′), (b) and the bias (c) per configuration; one JSON object per line (scripts/bench.sh runs it).
// --scaling (scaling.h): `tiled`'s whole module frame (VPL generation, culling, shading, filter) and its
// counters against the VPL count, interleaved, with the fitted exponent; one JSON object per line.
//
// Each benchmark renders the G-buffer and RSM once, then times only the module's `cull_shade` pass (wall
// clock with glFinish on llvmpipe, GPU timestamps elsewhere) over --frames repetitions and reports the
// median. Counters: positives / false / true positives per pixel (glossy and diffuse), rmse_vs_nocull, the
// root-mean-square difference to `nocull` with the same seeds and δ (0 for an exact culling method), and
// largest_difference_vs_nocull, the largest per-pixel difference relative to nocull's value.
// Run time against error: --deltas sweeps δ, and --reference adds rmse_vs_reference and relative_rmse, the
// error of each δ's estimate against the exact `reference` (every VPL, no roulette; expensive: size it).
// --glossy-receivers on also renders L_s and adds the same three errors for it (specular_rmse_vs_nocull,
// specular_rmse_vs_reference, specular_relative_rmse); --receiver-roulette off,on runs each δ with the
// constant-δ and the receiver-aware roulette (Settings::receiverRoulette), whose time then includes its
// per-frame reduction and range pass (vpl_generation, which a frame with an unchanged RSM skips otherwise).
// --filter on (off by default) filters E and L_s as a host frame does and adds the filter to the time: the
// errors are then those of the filtered images against the unfiltered `reference` (`nocull` is filtered
// too, so rmse_vs_nocull stays 0 for an exact method), and include the filter's bias: `room`'s reference
// has receivers a few 1e-4 from a VPL (E up to ~200 against a mean of 0.3), which the filter spreads.
// A llvmpipe millisecond is not a GPU millisecond: compare the ratios within one run. After the benchmarks,
// stderr gets the paper's table: per method and bound, positives, evaluations and true positives per
// pixel (glossy and diffuse) and the median cull_shade time.
// Visibility: the benchmarks render with `rays`, as slc_render does (--visibility, --visibility-rays; with
// counters rays_per_pixel and nodes_per_ray); --reference's truth is then `reference` with `exact`, the
// visible sum of the same VPLs. The sweeps and studies above measure the culling against V = 1's truths
// and keep visibility off.
#include "io/output_files.h"
#include "flags.h"
#include "gl/context.h"
#include "io/image_compare.h"
#include "scaling.h"
#include "sweep.h"
#include "temporal.h"
#include "visibility.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "scene/scene.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace {

struct BenchOptions {
    std::string scene = "caustic";
    glm::ivec2 size{1920, 1080};
    int vpls = slc::kDefaultVplSites, interleave = slc::kDefaultInterleave, frames = 5;
    std::vector<float> deltas = {0.0f};  // 0 = the module's default
    bool reference = false;
    bool glossyReceivers = false;
    std::vector<bool> receiverRoulettes = {false};  // with glossy receivers: constant δ, receiver-aware
    bool pixelTests = false, flatCulling = false, halfZLists = false, filter = false;
    slc::VplKinds kinds = slc::VplKinds::Glossy;
    slc::Visibility visibility = engine::kSampleVisibility;
    float visibilityRayThreshold = 0.0f;  // 0 = the module's default
    std::vector<slc::Method> methods = {slc::Method::Tiled};
    std::vector<slc::Bound> bounds = slc::allValues<slc::Bound>();  // every bound the module has
    engine::Backend backend = engine::Backend::Auto;
    bool scaling = false, sweep = false, temporal = false, visibilityCurve = false;
    slcbench::TemporalOptions temporalOptions;      // --temporal: --scenes, --size, --results, --cache, --commit too
    slcbench::VisibilityOptions visibilityOptions;  // --visibility-curve: the same shared flags
    slcbench::ScalingOptions scalingOptions;
    slcbench::SweepOptions sweepOptions;  // the lists --scenes ... --culls, --results and --frames fill both
    bool sizeGiven = false, framesGiven = false;
};

// Strict, as slc_render's flags (flags.h): a bad value is a UsageError, exit 2.
// The sweep's own flags (sweep.h), into `sw`; false for any other flag.
bool parseSweepFlag(const std::string& flag, const std::function<std::string()>& value, slcbench::SweepOptions& sw) {
    using namespace slcrender;
    if (flag == "--interleaves") {
        sw.interleaves.clear();
        for (const std::string& k : parseList(flag, value()))
            sw.interleaves.push_back(int(parseInteger(flag, k, 1, slc::kMaxInterleave)));
    } else if (flag == "--tiles") {
        sw.tiles.clear();
        for (const std::string& t : parseList(flag, value()))
            sw.tiles.push_back(int(parseInteger(flag, t, 1, slc::kMaxTile)));
    } else if (flag == "--filters") {
        sw.filters.clear();
        for (const std::string& f : parseList(flag, value())) sw.filters.push_back(parseOnOff(flag, f));
    } else if (flag == "--sizes") {
        sw.sizes.clear();
        for (const std::string& z : parseList(flag, value())) sw.sizes.push_back(parseSize(flag, z));
    } else if (flag == "--roughness-scales") {
        sw.roughnessScales.clear();
        for (const std::string& r : parseList(flag, value())) sw.roughnessScales.push_back(parsePositive(flag, r));
    } else if (flag == "--min-distances") {
        sw.minDistances.clear();
        for (const std::string& l : parseList(flag, value())) {
            sw.minDistances.push_back(parseNumbers(flag, l, 1, 1).front());
            if (!(sw.minDistances.back() >= 0.0f)) throw UsageError(flag + ": expected numbers >= 0, got '" + l + "'");
        }
    } else if (flag == "--bias-seeds")
        sw.biasSeeds = int(parseInteger(flag, value(), 2, 1000));
    else if (flag == "--converged-sites")
        sw.convergedSites = int(parseInteger(flag, value(), 1, slc::kMaxVplSites));
    else if (flag == "--converged-rsm-size")
        sw.convergedRsmSize = int(parseInteger(flag, value(), 1, 16384));
    else if (flag == "--tag") {
        sw.tag = value();
        if (sw.tag.empty() || sw.tag.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string::npos)
            throw UsageError(flag + ": expected lower-case letters, digits and '_' (it names files), got '" + sw.tag +
                             "'");
    } else if (flag == "--errors") {
        const std::string v = value();
        if (v == "on") sw.errors = slcbench::ErrorTargets::All;
        else if (v == "a")
            sw.errors = slcbench::ErrorTargets::AAndBias;
        else if (v == "off")
            sw.errors = slcbench::ErrorTargets::None;
        else
            throw UsageError(flag + ": expected on, a or off, got '" + v + "'");
    } else if (flag == "--errors-up-to-sites")
        sw.errorsUpToSites = int(parseInteger(flag, value(), 1, slc::kMaxVplSites));
    else
        return false;
    return true;
}

BenchOptions parse(int& argc, char** argv) {
    using namespace slcrender;
    BenchOptions o;
    std::vector<char*> rest = {argv[0]};
    for (int i = 1; i < argc; ++i) {
        const std::string flag = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) throw UsageError(flag + ": missing value");
            return argv[++i];
        };
        slcbench::SweepOptions& sw = o.sweepOptions;
        if (parseSweepFlag(flag, value, sw)) continue;
        if (flag == "--scene") o.scene = value();
        else if (flag == "--size")
            o.size = parseSize(flag, value()), o.sizeGiven = true, sw.sizes = {o.size};
        else if (flag == "--scaling")
            o.scaling = true;
        else if (flag == "--sweep")
            o.sweep = true;
        else if (flag == "--temporal")
            o.temporal = true;
        else if (flag == "--visibility-curve")
            o.visibilityCurve = true;
        else if (flag == "--scenes")
            o.scalingOptions.scenes = sw.scenes = o.temporalOptions.scenes = o.visibilityOptions.scenes =
                parseList(flag, value());
        else if (flag == "--thresholds") {
            o.visibilityOptions.thresholds.clear();
            for (const std::string& t : parseList(flag, value()))
                o.visibilityOptions.thresholds.push_back(parsePositiveAtMost(flag, t, slc::kMaxVisibilityRayThreshold));
        } else if (flag == "--accumulated-frames")
            o.visibilityOptions.accumulatedFrames = int(parseInteger(flag, value(), 0, 4096));
        else if (flag == "--visibility")
            parseName(flag, value(), o.visibility);
        else if (flag == "--visibility-rays")
            o.visibilityRayThreshold = parsePositiveAtMost(flag, value(), slc::kMaxVisibilityRayThreshold);
        else if (flag == "--study-frames") {
            o.temporalOptions.frames.clear();
            for (const std::string& item : parseList(flag, value()))
                o.temporalOptions.frames.push_back(int(parseInteger(flag, item, 1, 4096)));
        } else if (flag == "--vpl-sets")
            o.temporalOptions.vplSets = o.visibilityOptions.vplSets = int(parseInteger(flag, value(), 1, 1000));
        else if (flag == "--truth-sets")
            o.temporalOptions.truthSets = o.visibilityOptions.truthSets = int(parseInteger(flag, value(), 1, 10000));
        else if (flag == "--truth-sites")
            o.temporalOptions.truthSites = int(parseInteger(flag, value(), 1, slc::kMaxVplSites));
        else if (flag == "--sites") {
            o.scalingOptions.sites.clear();
            for (const std::string& n : parseList(flag, value()))
                o.scalingOptions.sites.push_back(int(parseInteger(flag, n, 1, slc::kMaxVplSites)));
            sw.sites = o.scalingOptions.sites;
        } else if (flag == "--culls") {
            o.scalingOptions.flatCulling.clear();
            for (const std::string& c : parseList(flag, value()))
                o.scalingOptions.flatCulling.push_back(parseEither(flag, c, "hierarchical", "flat"));
            sw.flatCulling = o.scalingOptions.flatCulling;
        } else if (flag == "--results")
            o.scalingOptions.results = sw.results = o.temporalOptions.results = o.visibilityOptions.results = value();
        else if (flag == "--vpls")
            o.vpls = int(parseInteger(flag, value(), 1, slc::kMaxVplSites)), sw.sites = {o.vpls};
        else if (flag == "--interleave")
            o.interleave = int(parseInteger(flag, value(), 1, slc::kMaxInterleave)), sw.interleaves = {o.interleave};
        else if (flag == "--frames")
            o.frames = sw.frames = int(parseInteger(flag, value(), 1, 1000)), o.framesGiven = true;
        else if (flag == "--delta" || flag == "--deltas") {
            o.deltas.clear();
            for (const std::string& d : parseList(flag, value())) o.deltas.push_back(parsePositive(flag, d));
            sw.deltas = o.deltas;
        } else if (flag == "--out")
            sw.out = value();
        else if (flag == "--cache")
            sw.cache = o.temporalOptions.cache = o.visibilityOptions.cache = value();
        else if (flag == "--commit")
            sw.commit = o.temporalOptions.commit = o.visibilityOptions.commit = value();
        else if (flag == "--reference")
            o.reference = true;
        else if (flag == "--glossy-receivers")
            o.glossyReceivers = parseOnOff(flag, value());
        else if (flag == "--receiver-roulette") {
            o.receiverRoulettes.clear();
            for (const std::string& v : parseList(flag, value())) o.receiverRoulettes.push_back(parseOnOff(flag, v));
        } else if (flag == "--pixel-tests")
            o.pixelTests = parseOnOff(flag, value());
        else if (flag == "--filter")
            o.filter = parseOnOff(flag, value()), sw.filters = {o.filter};
        else if (flag == "--cull")
            o.flatCulling = parseEither(flag, value(), "hierarchical", "flat"), sw.flatCulling = {o.flatCulling};
        else if (flag == "--tile-lists")
            o.halfZLists = parseEither(flag, value(), "sub-tiles", "halfz");
        else if (flag == "--vpl-kinds")
            parseName(flag, value(), o.kinds);
        else if (flag == "--backend") {
            const std::string v = value();
            if (!engine::parse(v, o.backend)) throw UsageError(flag + ": unknown back end '" + v + "'");
            sw.backend = o.temporalOptions.backend = o.visibilityOptions.backend = o.backend;
        } else if (flag == "--methods")
            o.methods = sw.methods = parseNames<slc::Method>(flag, value());
        else if (flag == "--bounds")
            o.bounds = sw.bounds = parseNames<slc::Bound>(flag, value());
        else if (flag.rfind("--benchmark_", 0) == 0 || flag == "--help" || flag.rfind("--v=", 0) == 0)
            rest.push_back(argv[i]);
        else
            throw UsageError("unknown option '" + flag + "'");
    }
    argc = int(rest.size());
    for (int i = 0; i < argc; ++i) argv[i] = rest[std::size_t(i)];
    return o;
}

std::vector<glm::vec4> readTexture(GLuint texture, glm::ivec2 size) {
    std::vector<glm::vec4> out(std::size_t(size.x) * std::size_t(size.y));
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(glm::vec4)), out.data());
    return out;
}

// One row of the paper's table, filled by its benchmark.
struct TableRow {
    std::string name;
    slc::FrameStats counted;
    std::vector<double> ms;
};

struct Harness {
    std::unique_ptr<engine::GlContext> context;
    std::unique_ptr<engine::Renderer> renderer;
    slc::Settings base;
    std::map<std::pair<float, bool>, std::vector<glm::vec4>> nocull, nocullSpecular;  // per δ and receiver roulette
    std::vector<glm::vec4> reference, referenceSpecular;
    // One frame with the settings (and L_s when they ask for glossy receivers).
    void render(const slc::Settings& s) {
        renderer->slc().render(renderer->slcInputs(), s, renderer->irradianceTexture(),
                               s.glossyReceivers ? renderer->specularTexture() : 0);
    }
    std::vector<TableRow> table;  // in registration order
};

void printTable(const std::vector<TableRow>& rows) {
    std::cerr << "\n| benchmark | glossy positives / px | evaluations | true positives | diffuse positives / px | "
                 "evaluations | true positives | cull + shade (median) |\n|---|---|---|---|---|---|---|---|\n";
    for (const TableRow& r : rows) {
        const slc::KindCounters &g = r.counted.glossy, &d = r.counted.diffuse;
        std::ostringstream line;
        line.precision(3);
        line << std::fixed << "| " << r.name << " | " << g.positives << " | " << g.evaluations << " | "
             << g.truePositives << " | " << d.positives << " | " << d.evaluations << " | " << d.truePositives << " | ";
        line.precision(1);
        line << engine::median(r.ms) << " ms |\n";
        std::cerr << line.str();
    }
}

double rmse(const std::vector<glm::vec4>& a, const std::vector<glm::vec4>& b) {
    double sum = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        for (int c = 0; c < 3; ++c) sum += double(a[i][c] - b[i][c]) * (a[i][c] - b[i][c]);
    return std::sqrt(sum / double(a.size() * 3));
}
// RMSE relative to the reference's mean value (0 for a black reference).
double relativeRmse(const std::vector<glm::vec4>& image, const std::vector<glm::vec4>& reference) {
    double mean = 0.0;
    for (const glm::vec4& v : reference) mean += (v.x + v.y + v.z) / 3.0;
    mean /= double(reference.size());
    return mean > 0.0 ? rmse(image, reference) / mean : 0.0;
}

// The harness: its context, the scene's G-buffer and RSM, and the images the benchmarks compare with
// (nocull's per δ and receiver roulette; with --reference, the reference). Returns the exit status on a
// failure, 0 otherwise.
int prepare(Harness& h, const BenchOptions& options) {
    try {
        h.context = engine::createContext({options.backend, 0, 0, false, nullptr});
        h.renderer = std::make_unique<engine::Renderer>(h.context->procAddress(), slc::TimingClock::Auto);
        h.renderer->setScene(engine::makeBuiltinScene(options.scene));
        engine::RenderSettings settings;
        settings.size = options.size;
        settings.slc.vplSites = options.vpls;
        settings.slc.interleave = options.interleave;
        settings.slc.delta = options.deltas.front();
        settings.slc.kinds = options.kinds;
        settings.slc.filter = false;
        settings.slc.method = slc::Method::NoCull;
        settings.slc.visibility = options.visibility;  // so that the renderer's inputs carry the geometry
        settings.slc.visibilityRayThreshold = options.visibilityRayThreshold;
        if (std::string why = slc::validate(settings.slc); !why.empty()) {
            std::cerr << "slc_bench: " << why << "\n";
            return 2;
        }
        h.renderer->render(settings);
        h.base = settings.slc;
        h.base.pixelTests = options.pixelTests;
        h.base.filter = options.filter;
        h.base.flatCulling = options.flatCulling;
        h.base.halfZLists = options.halfZLists;
        h.base.glossyReceivers = options.glossyReceivers;
        for (float delta : options.deltas)
            for (bool receiverRoulette : options.receiverRoulettes) {
                slc::Settings s = h.base;
                s.delta = delta;
                s.receiverRoulette = receiverRoulette;
                h.render(s);
                h.nocull[{delta, receiverRoulette}] = readTexture(h.renderer->irradianceTexture(), options.size);
                if (s.glossyReceivers)
                    h.nocullSpecular[{delta, receiverRoulette}] =
                        readTexture(h.renderer->specularTexture(), options.size);
            }
        if (options.reference) {
            slc::Settings s = h.base;
            s.method = slc::Method::Reference;
            s.filter = false;  // the exact sum: nothing to filter
            if (s.visibility != slc::Visibility::Off) s.visibility = slc::Visibility::Exact;  // no ray roulette
            h.render(s);
            h.reference = readTexture(h.renderer->irradianceTexture(), options.size);
            if (s.glossyReceivers) h.referenceSpecular = readTexture(h.renderer->specularTexture(), options.size);
        }
    } catch (const std::exception& e) {
        std::cerr << "slc_bench: error: " << e.what() << "\n";
        return 1;
    }
    return 0;
}

// One benchmark: a frame with counters (untimed; it also warms the programs up), then the timed frames, and
// the counters and errors beside the time.
struct CullShadeCase {
    std::size_t row;
    slc::Method method;
    slc::Bound bound;
    float delta;
    bool receiverRoulette;
    glm::ivec2 size;
};
void runCullShade(benchmark::State& state, Harness& h, const CullShadeCase& c) {
    const std::size_t row = c.row;
    const float delta = c.delta;
    const bool receiverRoulette = c.receiverRoulette;
    const glm::ivec2 size = c.size;
    slc::Settings s = h.base;
    s.method = c.method;
    s.bound = c.bound;
    s.delta = delta;
    s.receiverRoulette = receiverRoulette;
    s.counters = true;  // one untimed frame with counters, and the JIT warm-up
    h.render(s);
    const slc::FrameStats counted = h.renderer->slc().stats();
    h.table[row].counted = counted;
    const std::vector<glm::vec4> image = readTexture(h.renderer->irradianceTexture(), size);
    const std::vector<glm::vec4> specular =
        s.glossyReceivers ? readTexture(h.renderer->specularTexture(), size) : std::vector<glm::vec4>{};
    s.counters = false;
    for (auto _ : state) {
        h.render(s);
        // cull_shade, and what the receiver-aware roulette adds to a frame whose RSM did not
        // change: its reduction and range pass (vpl_generation, skipped otherwise); with
        // --filter on, the filter of E (and of L_s).
        double ms = 0.0;
        for (const slc::PassTime& p : h.renderer->slc().passTimes())
            if (p.name == "cull_shade" || p.name == "vpl_generation" || p.name == "filter") ms += p.ms;
        state.SetIterationTime(ms * 1e-3);
        h.table[row].ms.push_back(ms);
    }
    state.counters["glossy_positives"] = counted.glossy.positives;
    state.counters["glossy_evaluations"] = counted.glossy.evaluations;
    state.counters["diffuse_evaluations"] = counted.diffuse.evaluations;
    state.counters["glossy_false_positives"] = counted.glossy.falsePositives;
    state.counters["glossy_true_positives"] = counted.glossy.truePositives;
    state.counters["diffuse_positives"] = counted.diffuse.positives;
    state.counters["diffuse_true_positives"] = counted.diffuse.truePositives;
    if (s.visibility != slc::Visibility::Off) {
        state.counters["rays_per_pixel"] = counted.visibility.raysPerPixel;
        state.counters["nodes_per_ray"] = counted.visibility.nodesPerRay;
    }
    state.counters["rmse_vs_nocull"] = rmse(image, h.nocull.at({delta, receiverRoulette}));
    state.counters["largest_difference_vs_nocull"] =
        engine::largestRelativeDifference(image, h.nocull.at({delta, receiverRoulette}));
    if (!h.reference.empty()) {
        state.counters["rmse_vs_reference"] = rmse(image, h.reference);
        state.counters["relative_rmse"] = relativeRmse(image, h.reference);
    }
    if (!specular.empty()) {
        state.counters["specular_rmse_vs_nocull"] = rmse(specular, h.nocullSpecular.at({delta, receiverRoulette}));
        if (!h.referenceSpecular.empty()) {
            state.counters["specular_rmse_vs_reference"] = rmse(specular, h.referenceSpecular);
            state.counters["specular_relative_rmse"] = relativeRmse(specular, h.referenceSpecular);
        }
    }
}

}  // namespace

int main(int argc, char** argv) {
    engine::reportFileSizeLimitAsAnError();
    BenchOptions options;
    try {
        options = parse(argc, argv);
    } catch (const slcrender::UsageError& e) {
        std::cerr << "slc_bench: " << e.what() << "\n";
        return 2;
    }
    if (options.sweep) return slcbench::runSweep(options.sweepOptions);
    if (options.temporal) {
        if (options.sizeGiven) options.temporalOptions.size = options.size;
        return slcbench::runTemporalStudy(options.temporalOptions);
    }
    if (options.visibilityCurve) {
        if (options.sizeGiven) options.visibilityOptions.size = options.size;
        return slcbench::runVisibilityStudy(options.visibilityOptions);
    }
    if (options.scaling) {
        slcbench::ScalingOptions& so = options.scalingOptions;
        if (options.sizeGiven) so.size = options.size;
        if (options.framesGiven) so.frames = options.frames;
        so.interleave = options.interleave;
        so.backend = options.backend;
        for (const std::string& scene : so.scenes) try {
                engine::makeBuiltinScene(scene);
            } catch (const std::invalid_argument& e) {
                std::cerr << "slc_bench: --scenes: " << e.what() << "\n";
                return 2;
            }
        return slcbench::runScaling(so);
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;

    Harness h;
    if (const int status = prepare(h, options); status != 0) return status;
    benchmark::AddCustomContext("gl_renderer", h.context->renderer());
    benchmark::AddCustomContext("timing_clock", slc::toString(h.renderer->timingClock()));
    benchmark::AddCustomContext("scene", options.scene);
    benchmark::AddCustomContext("size", std::to_string(options.size.x) + "x" + std::to_string(options.size.y));
    benchmark::AddCustomContext("vpls", std::to_string(options.vpls));
    benchmark::AddCustomContext("interleave", std::to_string(options.interleave));
    benchmark::AddCustomContext("vpl_kinds", slc::toString(options.kinds));

    benchmark::AddCustomContext("pixel_tests", options.pixelTests ? "on" : "off");
    benchmark::AddCustomContext("filter", options.filter ? "on" : "off");
    benchmark::AddCustomContext("cull", options.flatCulling ? "flat" : "hierarchical");
    benchmark::AddCustomContext("tile_lists", options.halfZLists ? "halfz" : "sub-tiles");
    benchmark::AddCustomContext("glossy_receivers", options.glossyReceivers ? "on" : "off");
    benchmark::AddCustomContext("visibility", slc::toString(options.visibility));

    for (float delta : options.deltas)
        for (bool receiverRoulette : options.receiverRoulettes)
            for (slc::Method method : options.methods) {
                const bool bounded = slc::methodTraits(method).culls;
                const std::vector<slc::Bound> bounds =
                    bounded ? options.bounds : std::vector<slc::Bound>{slc::Bound::Ellipsoid};
                for (slc::Bound bound : bounds) {
                    std::string name = std::string("cull_shade/") + slc::toString(method);
                    if (bounded) name += std::string("/") + slc::toString(bound);
                    if (delta > 0.0f) name += "/delta:" + std::to_string(delta);
                    if (options.glossyReceivers && options.receiverRoulettes.size() > 1)
                        name += receiverRoulette ? "/receiver-roulette:on" : "/receiver-roulette:off";
                    const std::size_t row = h.table.size();
                    h.table.push_back({name, {}, {}});
                    benchmark::RegisterBenchmark(
                        name.c_str(),
                        [&h, c = CullShadeCase{row, method, bound, delta, receiverRoulette, options.size}](
                            benchmark::State& state) { runCullShade(state, h, c); })
                        ->UseManualTime()
                        ->Unit(benchmark::kMillisecond)
                        ->Iterations(1)
                        ->Repetitions(options.frames)
                        ->ReportAggregatesOnly(true);
                }
            }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    printTable(h.table);
    return 0;
}
