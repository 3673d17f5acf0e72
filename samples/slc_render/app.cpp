#include "app.h"

#include "path.h"
#include "render/heatmap.h"
#include "io/output_files.h"
#include "io/image_io.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <functional>
#include <iostream>
#include <map>

namespace slcrender {

namespace {

using nlohmann::json;

json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }

// Names in the stats come from the file system, whose names are bytes: one that is not UTF-8 (a Latin-1
// file name) is written with U+FFFD for each invalid byte instead of failing the run.
// The "wrote" line of an output that was not renamed into place (output_files.h) says so, and why.
std::string inPlaceNote(const engine::OutputTarget& t) {
    return t.write == engine::OutputWrite::InPlace ? " (written in place: " + t.why + ")" : std::string();
}

std::string jsonText(const json& value) { return value.dump(2, ' ', false, json::error_handler_t::replace) + "\n"; }

json dumpVpls(const std::vector<slc::Vpl>& vpls, float delta, int interleave) {
    json list = json::array();
    for (const slc::Vpl& v : vpls) {
        json o = {{"kind", v.glossy ? "glossy" : "diffuse"},
                  {"site", v.site},
                  {"class", v.interleaveClass},
                  {"position", vec(v.position)},
                  {"normal", vec(v.normal)},
                  {"wi", vec(v.wi)},
                  {"flux", vec(v.flux)},
                  {"albedo", vec(v.albedo)},
                  {"f0", vec(v.f0)},
                  {"roughness", v.alpha},
                  {"xi", v.xi},
                  {"r", v.range},
                  {"center", vec(v.center)}};
        if (v.glossy) {
            o["axis"] = vec(v.axis);
            o["a"] = v.a;
            o["b"] = v.b;
        } else {
            o["radius"] = v.radius;
        }
        list.push_back(std::move(o));
    }
    return {{"delta", delta}, {"interleave", interleave}, {"vpls", std::move(list)}};
}

// The loader's line about the camera or the light (prefix "camera: ", "light: ") says what the file gave;
// a flag that overrides it replaces that line in place, so the log says what the frame uses.
void replaceLogLine(std::vector<std::string>& log, const std::string& prefix, const std::string& line) {
    auto first = std::find_if(log.begin(), log.end(), [&](const std::string& l) { return l.rfind(prefix, 0) == 0; });
    if (first == log.end()) {
        log.push_back(line);
        return;
    }
    *first = line;
    log.erase(std::remove_if(first + 1, log.end(), [&](const std::string& l) { return l.rfind(prefix, 0) == 0; }),
              log.end());
}

void applyOverrides(const Options& o, engine::Scene& scene) {
    if (o.camera) {
        applyCamera(*o.camera, scene.camera);
        replaceLogLine(scene.log, "camera: ", "camera: from --camera");
    }
    if (o.light) {
        applyLight(*o.light, scene.light);
        replaceLogLine(scene.log, "light: ", "light: from --light");
    }
    if (o.path && o.path->cameraAt(0)) replaceLogLine(scene.log, "camera: ", "camera: from --path");
    if (o.path && o.path->lightAt(0)) replaceLogLine(scene.log, "light: ", "light: from --path");
}

json temporalJson(const slc::Settings& settings, const slc::TemporalStats& t, glm::ivec2 size) {
    const slc::Settings s = slc::resolveDefaults(settings);
    json out = {{"mode", slc::toString(s.temporal)}};
    if (!t.accumulating) return out;
    out["change"] = slc::toString(s.temporalChange);
    out["history_cap"] = s.historyCap;
    out["kept"] = t.kept;
    out["reset"] = t.reset;
    out["gradient_test"] = t.gradient;
    out["history_frames"] = t.meanHistory;
    out["rejected_share"] = t.rejectedShare;
    out["history_bytes_per_pixel"] = double(t.historyBytes) / (double(size.x) * double(size.y));
    return out;
}

// With counters (rays a pixel): the ray rate twice, the frame's rays over its cull_shade pass, where they
// are cast (with the culling and the shading: a lower bound), and over trace_ms, that pass's time less the
// same pass's without visibility (VisibilityStats::traceMs).
json visibilityJson(const slc::Settings& settings, const slc::FrameStats& stats, glm::ivec2 size) {
    const slc::VisibilityStats& v = stats.visibility;
    const slc::Settings s = slc::resolveDefaults(settings);
    json out = {{"mode", slc::toString(s.visibility)}};
    if (!v.enabled) return out;
    out["epsilon_relative"] = s.visibilityEpsilon;
    if (s.visibility == slc::Visibility::Rays) out["ray_threshold"] = s.visibilityRayThreshold;
    out["epsilon"] = v.epsilon;
    out["geometry_version"] = v.version;
    out["rebuilt"] = v.rebuilt;
    out["triangles"] = v.triangles;
    out["skipped_triangles"] = v.skippedTriangles;
    out["bvh_nodes"] = v.nodes;
    out["bvh_depth"] = v.depth;
    out["bvh_bytes"] = v.bytes;
    out["build_ms"] = v.buildMs;
    if (stats.countersValid) {
        out["rays_per_pixel"] = v.raysPerPixel;
        out["bvh_nodes_per_ray"] = v.nodesPerRay;
        for (const slc::PassTime& p : stats.passes)
            if (p.name == "cull_shade" && p.ms > 0.0)
                out["rays_per_second_in_cull_shade"] = raysPerSecond(v, size, p.ms);
        out["cull_shade_without_visibility_ms"] = v.cullShadeWithoutVisibilityMs;
        out["trace_ms"] = v.traceMs;
        if (v.traceMs > 0.0) out["rays_per_second"] = raysPerSecond(v, size, v.traceMs);
    }
    return out;
}

json countersJson(const slc::FrameStats& stats) {
    auto counters = [](const slc::KindCounters& c) {
        return json{{"positives", c.positives},
                    {"evaluations", c.evaluations},
                    {"true_positives", c.truePositives},
                    {"false_positives", c.falsePositives}};
    };
    return {{"glossy", counters(stats.glossy)}, {"diffuse", counters(stats.diffuse)}};
}

}  // namespace

// Every output is planned before anything renders (output_files.h): a missing folder, a folder given as a
// file or two outputs on one file fail the run at once, before an old output could be replaced.
void checkOutputs(const Options& o) {
    const std::string* const images[] = {&o.outExr,      &o.outPng,      &o.outGbuffer, &o.outIndirectSpecular,
                                         &o.outIndirect, &o.outDumpVpls, &o.outHeatmap};
    auto check = [&](const std::function<std::string(const std::string&)>& pathOf, bool withStats) {
        engine::OutputSet set;
        for (const std::string* pattern : images)
            if (!pattern->empty()) set.plan(pathOf(*pattern));
        if (withStats && !o.outStats.empty()) set.plan(o.outStats);
    };
    if (!o.path) return check([](const std::string& path) { return path; }, true);
    for (int frame = 0; frame < o.frames; ++frame)
        check([&](const std::string& pattern) { return framePatternPath(pattern, frame); }, false);
    if (!o.outStats.empty()) engine::planOutput(o.outStats);
}

namespace {

// Every image output of the last frame rendered, to `pathOf(pattern)`, into `outputs`; `labels` says what
// each is, for the "wrote" lines once the set is committed.
void addImages(const Options& o, engine::Renderer& renderer,
               const std::function<std::string(const std::string&)>& pathOf, engine::OutputSet& outputs,
               std::vector<std::string>& labels) {
    auto add = [&](const std::string& pattern, const std::string& label,
                   const std::function<std::string(const std::string&)>& encode) {
        if (pattern.empty()) return;
        const std::string path = pathOf(pattern);
        const std::size_t index = outputs.plan(path);
        outputs.set(index, encode(path));
        labels.push_back(label + ": " + path + inPlaceNote(outputs.targets()[index]));
    };
    add(o.outExr, "EXR", [&](const std::string& p) { return engine::encodeExr(p, renderer.readRadiance()); });
    add(o.outPng, "PNG",
        [&](const std::string& p) { return engine::encodePng(p, o.size.x, o.size.y, renderer.readDisplay()); });
    add(o.outGbuffer, "G-buffer", [&](const std::string& p) { return engine::encodeExr(p, renderer.readGbuffer()); });
    add(o.outIndirectSpecular, "indirect specular",
        [&](const std::string& p) { return engine::encodeExr(p, renderer.readSpecular()); });
    add(o.outIndirect, "indirect", [&](const std::string& p) { return engine::encodeExr(p, renderer.readIndirect()); });
    add(o.outDumpVpls, "VPLs", [&](const std::string&) {
        return jsonText(dumpVpls(renderer.slc().dumpVpls(), o.slc.delta, slc::resolveDefaults(o.slc).interleave));
    });
    if (!o.outHeatmap.empty()) {
        const engine::HeatmapImage heatmap =
            engine::makeHeatmap(renderer.slc().pixelCounters(), o.size.x, o.size.y, o.heatmapOf);
        add(o.outHeatmap, "heatmap",
            [&](const std::string& p) { return engine::encodePng(p, heatmap.width, heatmap.height, heatmap.rgba); });
        labels.back() += " (full brightness = " + std::to_string(heatmap.maxPositives) +
                         (o.heatmapOf == engine::HeatmapCount::Evaluations ? " glossy evaluations)"
                          : o.heatmapOf == engine::HeatmapCount::Rays      ? " shadow rays)"
                                                                           : " positive glossy VPLs)");
    }
}

// The frames' pass times in first-seen order, their totals, and with a path each frame's entry.
struct FrameLog {
    std::vector<std::string> order, engineSkipped;  // the last frame's skipped engine passes
    std::map<std::string, std::vector<double>> times;
    std::vector<double> totals;
    json perFrame = json::array();

    json add(const engine::FrameTimes& t) {
        json framePasses = json::object();
        for (const slc::PassTime& p : t.passes) {
            if (!times.count(p.name)) order.push_back(p.name);
            times[p.name].push_back(p.ms);
            framePasses[p.name] = p.ms;
        }
        framePasses["total"] = t.totalMs;
        totals.push_back(t.totalMs);
        engineSkipped = t.skippedPasses;
        return framePasses;
    }
    json medians() {
        json passes = json::object();
        for (const std::string& name : order) passes[name] = engine::median(times[name]);
        passes["total"] = engine::median(totals);
        return passes;
    }
};

// The distance clamp's removed energy: this frame's E against the same frame without the clamp (same
// seeds, inputs and filter), rendered last so that no output sees it.
double minDistanceRemoved(const Options& o, engine::Renderer& renderer, const engine::RenderSettings& settings) {
    if (!(o.slc.minDistance > 0.0f)) return 0.0;
    auto sum = [](const engine::ImageF& image) {
        double s = 0.0;
        for (float v : image.pixels) s += v;
        return s;
    };
    const double clamped = sum(renderer.readIrradiance());
    slc::Settings unclamped = settings.slc;
    unclamped.minDistance = 0.0f;
    unclamped.counters = false;
    renderer.slc().render(renderer.slcInputs(), unclamped, renderer.irradianceTexture(),
                          unclamped.glossyReceivers ? renderer.specularTexture() : 0);
    const double full = sum(renderer.readIrradiance());
    return full > 0.0 ? 1.0 - clamped / full : 0.0;
}

// The --stats document of the run (docs/cli.md lists its keys).
json statsJson(const Options& o, const engine::Scene& scene, const engine::GlContext& context,
               engine::Renderer& renderer, const engine::RenderSettings& settings, const slc::FrameStats& stats,
               FrameLog& log, double loadMs) {
    // The last frame's skipped passes: the engine's, then the module's.
    std::vector<std::string> skipped = log.engineSkipped;
    skipped.insert(skipped.end(), stats.skippedPasses.begin(), stats.skippedPasses.end());
    const engine::Bounds bounds = scene.bounds();
    const double removed = minDistanceRemoved(o, renderer, settings);
    json out = {
        {"scene", scene.name},
        {"size", json::array({o.size.x, o.size.y})},
        {"backend", engine::toString(context.backend())},
        {"gl_renderer", context.renderer()},
        {"gl_version", context.version()},
        {"timing_clock", slc::toString(renderer.timingClock())},
        {"frames", o.frames},
        {"load_ms", loadMs},
        {"passes_ms", log.medians()},
        {"method", slc::toString(o.slc.method)},
        {"bound", slc::toString(o.slc.bound)},
        {"vpl_kinds", slc::toString(o.slc.kinds)},
        {"vpls", stats.vplSites},
        {"vpl_windows", stats.vplWindows},
        {"vpl_texel_reads", stats.vplTexelReads},
        {"diffuse_vpls", stats.diffuseVpls},
        {"glossy_vpls", stats.glossyVpls},
        {"delta", o.slc.delta},
        {"seed", o.slc.seed},
        {"vpl_seed", o.slc.vplSeed},
        {"rsm_size", engine::resolvedRsmSize(settings)},
        {"interleave", slc::resolveDefaults(o.slc).interleave},
        {"glossy_interleave", slc::resolveDefaults(o.slc).glossyInterleave},
        {"filter", o.slc.filter},
        {"filter_edge", slc::toString(o.slc.filterEdge)},
        {"glossy_vpl_lobes", slc::toString(o.slc.glossyVpls)},
        {"site_sampling", slc::toString(o.slc.siteSampling)},
        {"pixel_tests", o.slc.pixelTests},
        {"glossy_receivers", o.slc.glossyReceivers},
        {"receiver_roulette", o.slc.glossyReceivers && o.slc.receiverRoulette},
        {"range_scale", stats.rangeScale},
        {"min_distance", o.slc.minDistance},
        {"min_distance_removed", removed},
        {"tile_lists", o.slc.halfZLists ? "halfz" : "sub-tiles"},
        {"cull", o.slc.flatCulling ? "flat" : "hierarchical"},
        {"exposure", o.exposure},
        {"skipped_passes", skipped},
        {"triangles", scene.triangleCount()},
        {"light", engine::toString(scene.light.type)},
        {"roughness_scale", o.roughnessScale},
        {"scene_bounds", {{"min", vec(bounds.min)}, {"max", vec(bounds.max)}}},
    };
    if (!stats.conservative.empty()) out["conservative"] = stats.conservative;
    if (log.totals.size() > 1)
        out["frames_ms"] = {
            {"first", log.totals.front()},
            {"later_median", engine::median(std::vector<double>(log.totals.begin() + 1, log.totals.end()))}};
    if (stats.countersValid) out["counters"] = countersJson(stats);
    out["temporal"] = temporalJson(o.slc, stats.temporal, o.size);
    out["visibility"] = visibilityJson(o.slc, stats, o.size);
    if (o.path) out["per_frame"] = std::move(log.perFrame);
    return out;
}

}  // namespace

double raysPerSecond(const slc::VisibilityStats& v, glm::ivec2 size, double ms) {
    return ms > 0.0 ? v.raysPerPixel * double(size.x) * double(size.y) / (ms * 1e-3) : 0.0;
}

int run(const Options& o) {
    std::vector<std::string> written;
    try {
        checkOutputs(o);
        auto context = engine::createContext({o.backend, 0, 0, false, nullptr});
        if (!context->note().empty()) std::cerr << "slc_render: note: " << context->note() << "\n";
        engine::gl::DebugOutput debug([](GLenum type, GLenum, const std::string& message) {
            if (type == GL_DEBUG_TYPE_ERROR) std::cerr << "slc_render: GL error: " << message << "\n";
        });
        engine::GltfOptions gltf;
        gltf.allowOutsideAssets = o.allowOutsideAssets;
        const auto loadStart = std::chrono::steady_clock::now();
        engine::Scene scene = engine::loadScene(o.scene, gltf);
        // The scene file's parse and decode, on the CPU (a procedural scene's build for the built-ins).
        const double loadMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - loadStart).count();
        applyOverrides(o, scene);
        for (const std::string& line : scene.log) std::cerr << "slc_render: " << line << "\n";
        engine::Renderer renderer(context->procAddress(), o.timing);
        renderer.setScene(scene);

        engine::RenderSettings settings;
        settings.size = o.size;
        settings.exposure = o.exposure;
        settings.rsmSize = o.rsmSize;
        settings.shadowSize = o.shadowSize;
        settings.roughnessScale = o.roughnessScale;
        settings.slc = o.slc;

        FrameLog log;
        const engine::Camera baseCamera = scene.camera;
        const engine::Light baseLight = scene.light;
        // A path's frame: its camera and light, or the scene's (with --camera and --light applied).
        auto setFrame = [&](int frame) {
            if (!o.path) return;
            engine::Camera camera = baseCamera;
            engine::Light light = baseLight;
            if (auto c = o.path->cameraAt(frame)) applyCamera(*c, camera);
            if (auto l = o.path->lightAt(frame)) applyLight(*l, light);
            renderer.setCamera(camera);
            renderer.setLight(light);
        };
        auto commit = [&](engine::OutputSet& outputs, std::vector<std::string>& labels) {
            outputs.commit();
            written.insert(written.end(), labels.begin(), labels.end());
            labels.clear();
        };
        if (o.frames > 1) {
            // A warm-up frame compiles every program (llvmpipe's JIT), then frame 1 renders everything again
            // and frames 2..N reuse what nothing changed (shadow map, RSM; VPLs without accumulation):
            // frames_ms compares them. The warm-up joins no history: frame 0 starts the accumulation anew.
            setFrame(0);
            renderer.render(settings);
            renderer.invalidateLight();
        }
        for (int frame = 0; frame < o.frames; ++frame) {
            setFrame(frame);
            settings.frameIndex = std::uint32_t(frame);
            const engine::FrameTimes t = renderer.render(settings);
            json framePasses = log.add(t);
            if (!o.path) continue;
            const slc::FrameStats frameStats = renderer.slc().stats();
            std::vector<std::string> skipped = t.skippedPasses;
            skipped.insert(skipped.end(), frameStats.skippedPasses.begin(), frameStats.skippedPasses.end());
            json entry = {{"frame", frame},
                          {"passes_ms", framePasses},
                          {"skipped_passes", skipped},
                          {"temporal", temporalJson(o.slc, frameStats.temporal, o.size)}};
            if (frameStats.countersValid) entry["counters"] = countersJson(frameStats);
            log.perFrame.push_back(std::move(entry));
            engine::OutputSet outputs;
            std::vector<std::string> labels;
            addImages(
                o, renderer, [&](const std::string& pattern) { return framePatternPath(pattern, frame); }, outputs,
                labels);
            commit(outputs, labels);
        }
        if (debug.errorCount() > 0)
            throw std::runtime_error(std::to_string(debug.errorCount()) + " GL error(s) while rendering");

        const slc::FrameStats stats = renderer.slc().stats();
        // Without a path, every output is one set: all written, or (failing before the first rename) none.
        engine::OutputSet outputs;
        std::vector<std::string> labels;
        if (!o.path)
            addImages(
                o, renderer, [](const std::string& path) { return path; }, outputs, labels);
        if (!o.outStats.empty()) {
            const std::size_t index = outputs.plan(o.outStats);
            outputs.set(index, jsonText(statsJson(o, scene, *context, renderer, settings, stats, log, loadMs)));
            labels.push_back("stats: " + o.outStats + inPlaceNote(outputs.targets()[index]));
        }
        commit(outputs, labels);
        std::cout << "slc_render: " << scene.name << " " << o.size.x << "x" << o.size.y << " on " << context->renderer()
                  << " (" << engine::toString(context->backend()) << "), method " << slc::toString(o.slc.method) << ", "
                  << stats.diffuseVpls << " diffuse + " << stats.glossyVpls << " glossy VPLs, frame "
                  << engine::median(log.totals) << " ms (" << slc::toString(renderer.timingClock()) << " clock)\n";
        for (const std::string& line : written) std::cout << "  wrote " << line << "\n";
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "slc_render: error: " << e.what() << "\n";
        // A path's earlier frames are complete files: say which, so nobody takes them for old ones.
        for (const std::string& line : written) std::cerr << "slc_render: written before the error: " << line << "\n";
        return 1;
    }
}

int main(int argc, char** argv) {
    engine::reportFileSizeLimitAsAnError();
    Options options;
    try {
        options = parseOptions(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const UsageError& e) {
        std::cerr << "slc_render: " << e.what() << "\n(see slc_render --help)\n";
        return 2;
    }
    if (options.help) {
        std::cout << usage();
        return 0;
    }
    return run(options);
}

}  // namespace slcrender
