#include "scaling.h"

#include "io/output_files.h"
#include "render/renderer.h"
#include "render/timing.h"
#include "scene/scene.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

namespace slcbench {

namespace {

using nlohmann::json;

// The module's passes of one frame, by what the scaling rows report.
struct ModuleTimes {
    double module = 0, generation = 0, cullShade = 0, cull = 0, shade = 0, filter = 0;
};
ModuleTimes moduleTimes(const std::vector<slc::PassTime>& passes) {
    ModuleTimes t;
    for (const slc::PassTime& p : passes) {
        if (p.name == "vpl_generation") t.generation = p.ms;
        else if (p.name == "cull_shade")
            t.cullShade = p.ms;
        else if (p.name == "filter")
            t.filter = p.ms;
        else if (p.name == "cull_shade.shade")
            t.shade = p.ms;
        else if (p.name.rfind("cull_shade.", 0) == 0)
            t.cull += p.ms;  // depth, bounds, coarse, cull, refine
    }
    t.module = t.generation + t.cullShade + t.filter;
    return t;
}

// Each configuration renders with a renderer of its own, so that it keeps its buffers, as a host that
// renders one configuration does: with one renderer for all, every visit reallocated the VPL and tile
// buffers (hundreds of MiB at 2^20 sites), and their first touch inside the timed frame cost 2^20 sites
// about 10 % more.
struct Config {
    int sites = 0;
    bool flat = false;
    std::unique_ptr<engine::Renderer> renderer;
    std::vector<ModuleTimes> frames;
    slc::FrameStats counted;
};

// Least-squares slope of log y against log x.
double exponent(const std::vector<std::pair<double, double>>& points) {
    if (points.size() < 2) return 0.0;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [x, y] : points) {
        const double lx = std::log(x), ly = std::log(std::max(y, 1e-9));
        sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
    }
    const double n = double(points.size());
    return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

}  // namespace

int runScaling(const ScalingOptions& o) {
    try {
        auto context = engine::createContext({o.backend, 0, 0, false, nullptr});
        const slc::TimingClock clock = slc::resolveTimingClock(slc::TimingClock::Auto, context->renderer());
        std::ostringstream lines;
        std::cerr << "slc_bench --scaling on " << context->renderer() << " (" << slc::toString(clock) << " clock), "
                  << o.size.x << "x" << o.size.y << ", K = " << o.interleave << ", " << o.frames
                  << " frames per configuration, interleaved\n";
        for (const std::string& scene : o.scenes) {
            std::vector<Config> configs;
            for (int sites : o.sites)
                for (bool flat : o.flatCulling) {
                    Config c;
                    c.sites = sites;
                    c.flat = flat;
                    c.renderer = std::make_unique<engine::Renderer>(context->procAddress(), clock);
                    c.renderer->setScene(engine::makeBuiltinScene(scene));
                    configs.push_back(std::move(c));
                }
            auto settingsOf = [&](const Config& c, bool counters) {
                engine::RenderSettings s;
                s.size = o.size;
                s.slc.vplSites = c.sites;
                s.slc.interleave = o.interleave;
                s.slc.flatCulling = c.flat;
                s.slc.counters = counters;
                if (std::string why = slc::validate(s.slc); !why.empty()) throw std::invalid_argument(why);
                return s;
            };
            for (Config& c : configs) {  // warm-up (and its buffers), and the counters
                c.renderer->invalidateLight();
                c.renderer->render(settingsOf(c, true));
                c.counted = c.renderer->slc().stats();
            }
            for (int frame = 0; frame < o.frames; ++frame)
                for (Config& c : configs) {
                    c.renderer->invalidateLight();
                    c.frames.push_back(moduleTimes(c.renderer->render(settingsOf(c, false)).passes));
                    std::cerr << "\r  " << scene << ": frame " << frame + 1 << "/" << o.frames << ", " << c.sites
                              << " sites, " << (c.flat ? "flat" : "hierarchical") << "            " << std::flush;
                }
            std::cerr << "\n| scene | sites | cull | module ms (min-max) | cull ms | shade ms | positives / px | "
                         "true positives / px |\n|---|---|---|---|---|---|---|---|\n";
            std::map<bool, std::vector<std::pair<double, double>>> module, cullShade;
            for (const Config& c : configs) {
                auto med = [&](double ModuleTimes::*field) {
                    std::vector<double> v;
                    for (const ModuleTimes& t : c.frames) v.push_back(t.*field);
                    return engine::median(v);
                };
                std::vector<double> all;
                for (const ModuleTimes& t : c.frames) all.push_back(t.module);
                const double positives = c.counted.glossy.positives + c.counted.diffuse.positives;
                const double truePositives = c.counted.glossy.truePositives + c.counted.diffuse.truePositives;
                const double evaluations = c.counted.glossy.evaluations + c.counted.diffuse.evaluations;
                engine::RenderSettings s = settingsOf(c, false);
                json row = {{"scene", scene},
                            {"sites", c.sites},
                            {"cull_mode", c.flat ? "flat" : "hierarchical"},
                            {"cull_ms", med(&ModuleTimes::cull)},
                            {"shade_ms", med(&ModuleTimes::shade)},
                            {"cull_shade_ms", med(&ModuleTimes::cullShade)},
                            {"vpl_generation_ms", med(&ModuleTimes::generation)},
                            {"filter_ms", med(&ModuleTimes::filter)},
                            {"module_ms", med(&ModuleTimes::module)},
                            {"module_ms_min", *std::min_element(all.begin(), all.end())},
                            {"module_ms_max", *std::max_element(all.begin(), all.end())},
                            {"positives", positives},
                            {"true_positives", truePositives},
                            {"evaluations", evaluations},
                            {"glossy_vpls", c.counted.glossyVpls},
                            {"diffuse_vpls", c.counted.diffuseVpls},
                            {"size", {o.size.x, o.size.y}},
                            {"interleave", o.interleave},
                            {"rsm_size", engine::resolvedRsmSize(s)},
                            {"frames", o.frames},
                            {"gl_renderer", context->renderer()},
                            {"timing_clock", slc::toString(clock)}};
                lines << row.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
                module[c.flat].push_back({double(c.sites), med(&ModuleTimes::module)});
                cullShade[c.flat].push_back({double(c.sites), med(&ModuleTimes::cullShade)});
                std::ostringstream line;
                line.precision(1);
                line << std::fixed << "| " << scene << " | " << c.sites << " | " << (c.flat ? "flat" : "hierarchical")
                     << " | " << med(&ModuleTimes::module) << " (" << row["module_ms_min"].get<double>() << "-"
                     << row["module_ms_max"].get<double>() << ") | " << med(&ModuleTimes::cull) << " | "
                     << med(&ModuleTimes::shade) << " | " << positives << " | " << truePositives << " |\n";
                std::cerr << line.str();
            }
            for (bool flat : o.flatCulling)
                std::cerr << scene << ", " << (flat ? "flat" : "hierarchical") << ": module time ∝ sites^"
                          << exponent(module[flat]) << ", cull_shade ∝ sites^" << exponent(cullShade[flat]) << "\n";
        }
        if (!o.results.empty()) {
            engine::writeOutputFile(o.results, lines.str());
            std::cerr << "slc_bench: wrote " << o.results << "\n";
        }
        return 0;
    } catch (const std::exception& e) {
        std::cerr << "\nslc_bench: error: " << e.what() << "\n";
        return 1;
    }
}

}  // namespace slcbench
