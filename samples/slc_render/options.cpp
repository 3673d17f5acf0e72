#include "options.h"

#include <algorithm>

#include "flags.h"

#include "scene/scene.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <sstream>

namespace slcrender {

float defaultDelta(float exposure) { return slc::kDefaultDelta / exposure; }

std::string usage() {
    const auto n = [](auto value) { return std::to_string(value); };
    const auto g = [](float value) {  // the shortest form ("4", "0.0001")
        std::ostringstream text;
        text << value;
        return text.str();
    };
    const slc::Settings d = slc::resolveDefaults(Options{}.slc);
    return std::string(R"(usage: slc_render [options]

Renders one scene headless with one-bounce indirect light from VPLs (stochastic light culling).

Scene and output
  --scene NAME|FILE        built-in scene (room, caustic, diffuse) or a glTF 2.0 file (.gltf, .glb) [room]
  --allow-outside-assets   let a glTF file's buffer and image uris leave the file's folder [off]
  --camera X,Y,Z,DX,DY,DZ[,FOV]   camera position, view direction, vertical field of view in degrees
  --light TYPE,X,Y,Z,DX,DY,DZ,R,G,B,I   light: spot|directional|point, position, direction, colour,
                           intensity (W/sr; directional: W/m^2); spot cones are kept from the scene
  --roughness-scale S      multiply every material's roughness by S [1]
  --size WxH               output size in pixels [960x540]
  --out FILE.exr           final linear radiance (32-bit float R G B)
  --png FILE.png           tonemapped image
  --stats FILE.json        statistics: passes_ms, VPL counts, settings
  --gbuffer FILE.exr       G-buffer: P.X P.Y P.Z N.X N.Y N.Z albedo.R albedo.G albedo.B roughness metallic mask
                           F0.R F0.G F0.B
  --indirect FILE.exr      indirect radiance alone: (rho/pi)*E, plus L_s with --glossy-receivers on
  --indirect-specular FILE.exr   the receivers' indirect specular radiance L_s alone (needs
                           --glossy-receivers on)
  --dump-vpls FILE.json    every live VPL with its range and bound
  --heatmap FILE.png       positive glossy VPLs per pixel (brightness) and false discovery rate (hue),
                           with a legend; turns on --counters
  --heatmap-of C           positives | evaluations | rays: what the heatmap counts (evaluations: what
                           the pixel tests leave; rays: shadow rays, hue = the share of the contributing
                           VPLs traced) [positives]
  --exposure E             exposure before tonemapping [1]
GL
  --backend B              auto | egl | egl-surfaceless | egl-device | osmesa [auto: egl, else osmesa]
  --timing T               )") +
           slc::joinedNames<slc::TimingClock>(" | ") + R"( [auto: finish on software renderers, else query]
  --frames N               render N frames, report each pass's median [1]
  --path FILE.json         render a sequence: {"frames": N, "keys": [{"frame": 0, "camera": "...",
                           "light": "..."}, ...]} (the --camera / --light syntax, interpolated between
                           keys); the frame count is the path's, and every image output is then a
                           pattern with one %d or %0Nd (out/f%04d.png), written for each frame
Indirect light
  --method M               )" +
           slc::joinedNames<slc::Method>(" | ") + " [" + slc::toString(d.method) + R"(]
  --bound B                )" +
           slc::joinedNames<slc::Bound>(" | ") + " (culling methods) [" + slc::toString(d.bound) + R"(]
  --vpls N                 VPL sites sampled from the RSM [)" +
           n(d.vplSites) + ", at most " + n(slc::kMaxVplSites) + R"(]
  --vpl-kinds K            )" +
           slc::joinedNames<slc::VplKinds>(" | ") + ": which VPLs to shade [" + slc::toString(d.kinds) + R"(]
  --delta D                roulette threshold delta > 0 [2*pi/(256*exposure)]
  --seed S                 seed of the per-VPL random numbers xi [0]
  --vpl-seed S             seed of the RSM sites and the interleave shuffle [0]
  --interleave K           K x K interleaved sampling, 1 = none [)" +
           n(d.interleave) + ", at most " + n(slc::kMaxInterleave) + R"(]
  --glossy-interleave G    glossy VPLs interleaved G x G, a divisor of K (with the filter on and G < K
                           their part is filtered apart at radius max(G, 2)) [K/2 for an even K >= 4,
                           else K]
  --tile T                 tile size of the tiled method [)" +
           n(d.tile) + ", at most " + n(slc::kMaxTile) + R"(]
  --cull C                 hierarchical | flat: tiled tests each VPL against coarse tiles of 4 x 4 tiles
                           first, then only their survivors per tile; or every VPL per tile (the
                           paper's; same image) [hierarchical]
  --tile-lists L           sub-tiles | halfz: the list each pixel of a tile walks, its 4 x 4 sub-tile's
                           or its Modified HalfZ half's (the paper's; same image) [sub-tiles]
  --filter on|off          cross-bilateral filter of E [on]
  --glossy-vpls G          )" +
           slc::joinedNames<slc::GlossyVpls>(" | ") + R"(: glossy VPLs emit their RSM patch's lobe (mean
                           normal, roughness widened by the normals' spread) or their texel's [)" +
           slc::toString(d.glossyVpls) + R"(]
  --site-sampling S        )" +
           slc::joinedNames<slc::SiteSampling>(" | ") + R"(: one VPL site per stratum of the RSM, or
                           the same pattern warped towards the texels expected to give most light
                           (unbiased by 1/pdf) [)" +
           slc::toString(d.siteSampling) + R"(]
  --visibility V           )" +
           slc::joinedNames<slc::Visibility>(" | ") + R"(: VPL-to-receiver visibility: none (V = 1, light
                           leaks through walls), a shadow ray for every contributing VPL against the
                           scene's triangles, or for some of them by a second roulette (unbiased) [)" +
           slc::toString(d.visibility) + R"(]
  --visibility-epsilon E   the shadow ray's offset relative to the scene's diagonal, in (0, 0.01] [)" +
           g(d.visibilityEpsilon) + R"(]
  --visibility-rays T      rays: the shadow-ray roulette's threshold in units of delta; a VPL contributing
                           less than T delta is traced with probability contribution / (T delta) [)" +
           g(d.visibilityRayThreshold) + R"(]
  --filter-edge E          )" +
           slc::joinedNames<slc::FilterEdge>(" | ") + R"(: the filter's edge weight, the distance from the
                           pixel's tangent plane or the relative depth step (the old one, for
                           comparison: it bands grazing floors) [)" +
           slc::toString(d.filterEdge) + R"(]
  --glossy-receivers on|off   receivers reflect the VPLs through their GGX lobe too (indirect specular
                           L_s, unbiased, from the same VPLs and decisions) [off]
  --receiver-roulette on|off  with glossy receivers: each receiver raises its probability of evaluating
                           a VPL by its GGX lobe towards it (unbiased, less noise in L_s, more work);
                           off: the constant-delta roulette [off]
  --temporal T             )" +
           slc::joinedNames<slc::Temporal>(" | ") + R"(: accumulate blends each frame (its own VPL set)
                           into a reprojected per-pixel history; frame 0 is the off frame [off]
  --temporal-change C      )" +
           slc::joinedNames<slc::TemporalChange>(" | ") + R"(: when the light moves, keep the history
                           where it agrees with the frame (gradient) or drop it (reset) [gradient]
  --history-cap N          frames a pixel's history counts at most [)" +
           n(d.historyCap) + R"(]
  --min-distance L         evaluate 1/l^2 with l >= L world units (the classic VPL artefact fix; biased:
                           the stats' min_distance_removed is the share of E it removed); 0 = off [0]
  --pixel-tests on|off     evaluate a listed VPL only at pixels inside its bound and tangent half-space
                           (same image, less or more work) [off]
  --counters               count positive / true positive VPLs per pixel (in the stats)
  --conservative C         )" +
           slc::joinedNames<slc::Conservative>(" | ") + " (clustered method) [" + slc::toString(d.conservative) + R"(]
  --rsm-size N|auto        RSM resolution N x N; auto: the smallest power of two >= 512 with a texel
                           per VPL site (512 up to 262144 sites, 1024 for 2^20) [auto]
  --shadow-size N          shadow map resolution N x N [2048]
  --help                   this text
)";
}

std::vector<std::pair<const char*, const std::string*>> imageOutputs(const Options& o) {
    return {{"--out", &o.outExr},
            {"--png", &o.outPng},
            {"--gbuffer", &o.outGbuffer},
            {"--indirect", &o.outIndirect},
            {"--dump-vpls", &o.outDumpVpls},
            {"--heatmap", &o.outHeatmap},
            {"--indirect-specular", &o.outIndirectSpecular}};
}

namespace {

// Two outputs that name one file would overwrite each other: a usage error. With a path every image output
// is a frame pattern, so each is expanded for every frame first (frame 11 of --out c%d.exr is frame 1 of
// --gbuffer c1%d.exr). Files are compared after resolving links: a folder's once, and a file's own where it
// exists as a link.
void checkDistinctOutputs(const Options& o) {
    const std::pair<const char*, const std::string*> outputs[] = {
        {"--out", &o.outExr},           {"--png", &o.outPng},
        {"--stats", &o.outStats},       {"--gbuffer", &o.outGbuffer},
        {"--indirect", &o.outIndirect}, {"--dump-vpls", &o.outDumpVpls},
        {"--heatmap", &o.outHeatmap},   {"--indirect-specular", &o.outIndirectSpecular}};
    std::map<std::string, std::string> folders;  // a folder as written → the folder its links lead to
    auto resolved = [&](const std::string& file) {
        std::error_code ec;
        const std::filesystem::path written = std::filesystem::absolute(file, ec).lexically_normal();
        if (std::filesystem::is_symlink(written, ec)) return std::filesystem::weakly_canonical(written, ec).string();
        auto found = folders.find(written.parent_path().string());
        if (found == folders.end())
            found = folders
                        .emplace(written.parent_path().string(),
                                 std::filesystem::weakly_canonical(written.parent_path(), ec).string())
                        .first;
        return (std::filesystem::path(found->second) / written.filename()).string();
    };
    std::map<std::string, std::string> seen;  // file → the output that writes it, as a message names it
    for (const auto& [flag, path] : outputs) {
        if (path->empty()) continue;
        const bool pattern = o.path && std::string(flag) != "--stats";  // --stats is one file for the run
        for (int frame = 0; frame < (pattern ? o.frames : 1); ++frame) {
            const std::string file = pattern ? framePatternPath(*path, frame) : *path;
            const std::string who = pattern ? std::string(flag) + " (frame " + std::to_string(frame) + ")" : flag;
            if (auto [it, fresh] = seen.emplace(resolved(file), who); !fresh)
                throw UsageError(who + " and " + it->second + " both write '" + file + "'");
        }
    }
}

}  // namespace

namespace {

using FlagHandler = std::function<void(const std::string& flag, const std::string& value)>;

// The flags that take a value, each with what it sets in `o` (strictly parsed: flags.h).
std::map<std::string, FlagHandler> flagsWithValues(Options& o, bool& framesGiven) {
    return {
        {"--scene", [&](auto& f, auto& v) { o.scene = parsePath(f, v); }},
        {"--size", [&](auto& f, auto& v) { o.size = parseSize(f, v); }},
        {"--backend",
         [&](auto& f, auto& v) {
             if (!engine::parse(v, o.backend) || o.backend == engine::Backend::Glfw)
                 throw UsageError(f + ": expected auto, egl, egl-surfaceless, egl-device or osmesa, got '" + v + "'");
         }},
        {"--out", [&](auto& f, auto& v) { o.outExr = parsePath(f, v); }},
        {"--png", [&](auto& f, auto& v) { o.outPng = parsePath(f, v); }},
        {"--stats", [&](auto& f, auto& v) { o.outStats = parsePath(f, v); }},
        {"--gbuffer", [&](auto& f, auto& v) { o.outGbuffer = parsePath(f, v); }},
        {"--indirect", [&](auto& f, auto& v) { o.outIndirect = parsePath(f, v); }},
        {"--indirect-specular", [&](auto& f, auto& v) { o.outIndirectSpecular = parsePath(f, v); }},
        {"--dump-vpls", [&](auto& f, auto& v) { o.outDumpVpls = parsePath(f, v); }},
        {"--heatmap", [&](auto& f, auto& v) { o.outHeatmap = parsePath(f, v); }},
        {"--heatmap-of",
         [&](auto& f, auto& v) {
             const char* const names[] = {"positives", "evaluations", "rays"};
             const auto found = std::find(std::begin(names), std::end(names), v);
             if (found == std::end(names))
                 throw UsageError(f + ": expected positives, evaluations or rays, got '" + v + "'");
             o.heatmapOf = engine::HeatmapCount(found - std::begin(names));
         }},
        {"--frames",
         [&](auto& f, auto& v) {
             o.frames = int(parseInteger(f, v, 1, 1000));
             framesGiven = true;
         }},
        {"--timing", [&](auto& f, auto& v) { parseName(f, v, o.timing); }},
        {"--exposure", [&](auto& f, auto& v) { o.exposure = parsePositive(f, v); }},
        {"--method", [&](auto& f, auto& v) { parseName(f, v, o.slc.method); }},
        {"--bound", [&](auto& f, auto& v) { parseName(f, v, o.slc.bound); }},
        {"--vpls", [&](auto& f, auto& v) { o.slc.vplSites = int(parseInteger(f, v, 1, slc::kMaxVplSites)); }},
        {"--vpl-kinds", [&](auto& f, auto& v) { parseName(f, v, o.slc.kinds); }},
        {"--delta",
         [&](auto& f, auto& v) {
             o.slc.delta = parsePositive(f, v);
             o.deltaGiven = true;
         }},
        {"--seed", [&](auto& f, auto& v) { o.slc.seed = parseSeed(f, v); }},
        {"--vpl-seed", [&](auto& f, auto& v) { o.slc.vplSeed = parseSeed(f, v); }},
        {"--interleave", [&](auto& f, auto& v) { o.slc.interleave = int(parseInteger(f, v, 1, slc::kMaxInterleave)); }},
        {"--glossy-interleave",
         [&](auto& f, auto& v) { o.slc.glossyInterleave = int(parseInteger(f, v, 1, slc::kMaxInterleave)); }},
        {"--tile", [&](auto& f, auto& v) { o.slc.tile = int(parseInteger(f, v, 1, slc::kMaxTile)); }},
        {"--filter", [&](auto& f, auto& v) { o.slc.filter = parseOnOff(f, v); }},
        {"--filter-edge", [&](auto& f, auto& v) { parseName(f, v, o.slc.filterEdge); }},
        {"--glossy-vpls", [&](auto& f, auto& v) { parseName(f, v, o.slc.glossyVpls); }},
        {"--site-sampling", [&](auto& f, auto& v) { parseName(f, v, o.slc.siteSampling); }},
        {"--visibility", [&](auto& f, auto& v) { parseName(f, v, o.slc.visibility); }},
        {"--visibility-epsilon",
         [&](auto& f, auto& v) { o.slc.visibilityEpsilon = parsePositiveAtMost(f, v, slc::kMaxVisibilityEpsilon); }},
        {"--visibility-rays",
         [&](auto& f, auto& v) {
             o.slc.visibilityRayThreshold = parsePositiveAtMost(f, v, slc::kMaxVisibilityRayThreshold);
         }},
        {"--pixel-tests", [&](auto& f, auto& v) { o.slc.pixelTests = parseOnOff(f, v); }},
        {"--glossy-receivers", [&](auto& f, auto& v) { o.slc.glossyReceivers = parseOnOff(f, v); }},
        {"--receiver-roulette", [&](auto& f, auto& v) { o.slc.receiverRoulette = parseOnOff(f, v); }},
        {"--min-distance",
         [&](auto& f, auto& v) {
             o.slc.minDistance = parseNumbers(f, v, 1, 1).front();
             if (!(o.slc.minDistance >= 0.0f)) throw UsageError(f + ": expected a number >= 0, got '" + v + "'");
         }},
        {"--cull", [&](auto& f, auto& v) { o.slc.flatCulling = parseEither(f, v, "hierarchical", "flat"); }},
        {"--tile-lists", [&](auto& f, auto& v) { o.slc.halfZLists = parseEither(f, v, "sub-tiles", "halfz"); }},
        {"--conservative", [&](auto& f, auto& v) { parseName(f, v, o.slc.conservative); }},
        {"--rsm-size", [&](auto& f, auto& v) { o.rsmSize = v == "auto" ? 0 : int(parseInteger(f, v, 16, 4096)); }},
        {"--shadow-size", [&](auto& f, auto& v) { o.shadowSize = int(parseInteger(f, v, 16, 8192)); }},
        {"--roughness-scale", [&](auto& f, auto& v) { o.roughnessScale = parsePositive(f, v); }},
        {"--camera", [&](auto& f, auto& v) { o.camera = parseCamera(f, v); }},
        {"--light", [&](auto& f, auto& v) { o.light = parseLight(f, v); }},
        {"--path", [&](auto& f, auto& v) { o.path = readPathFile(f, parsePath(f, v)); }},
        {"--temporal", [&](auto& f, auto& v) { parseName(f, v, o.slc.temporal); }},
        {"--temporal-change", [&](auto& f, auto& v) { parseName(f, v, o.slc.temporalChange); }},
        {"--history-cap",
         [&](auto& f, auto& v) { o.slc.historyCap = int(parseInteger(f, v, 1, slc::kMaxHistoryCap)); }},
    };
}

// What no single flag can check: the default δ for the exposure, a path's frame count and patterns, the
// outputs' distinctness, what an output needs, and the module's own validation.
void checkCombination(Options& o, bool framesGiven) {
    if (!o.deltaGiven) {
        o.slc.delta = defaultDelta(o.exposure);
        if (!(o.slc.delta >= slc::kMinDelta))
            throw UsageError("--exposure " + formatNumber(o.exposure) +
                             ": the default delta 2*pi/(256*exposure) = " + formatNumber(o.slc.delta) +
                             " is below the smallest delta " + formatNumber(slc::kMinDelta) + "; give --delta");
        // A tiny exposure (1e-45) makes it infinite: said of --exposure, not of a delta nobody gave.
        if (!std::isfinite(o.slc.delta))
            throw UsageError("--exposure " + formatNumber(o.exposure) +
                             ": the default delta 2*pi/(256*exposure) is not a finite number; give a larger "
                             "exposure or --delta");
    }
    if (o.path) {
        if (framesGiven)
            throw UsageError("--frames and --path: the path gives the frame count (" + std::to_string(o.path->frames) +
                             ")");
        o.frames = o.path->frames;
        for (const auto& [flag, pattern] : imageOutputs(o))
            if (!pattern->empty()) checkFramePattern(flag, *pattern);
    }
    checkDistinctOutputs(o);
    if (!o.outIndirectSpecular.empty() && !o.slc.glossyReceivers)
        throw UsageError("--indirect-specular writes L_s, which only --glossy-receivers on computes");
    if (!o.outHeatmap.empty()) o.slc.counters = true;
    if (std::string why = slc::validate(o.slc); !why.empty()) throw UsageError(why);
}

}  // namespace

Options parseOptions(const std::vector<std::string>& args) {
    Options o;
    bool framesGiven = false;
    const std::map<std::string, FlagHandler> withValue = flagsWithValues(o, framesGiven);
    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string flag = args[i], value;
        bool inlineValue = false;
        if (const std::size_t eq = flag.find('='); flag.rfind("--", 0) == 0 && eq != std::string::npos) {
            value = flag.substr(eq + 1);
            flag = flag.substr(0, eq);
            inlineValue = true;
        }
        if (flag == "--help" || flag == "-h") {
            o.help = true;
            continue;
        }
        if (flag == "--counters" || flag == "--allow-outside-assets") {
            if (inlineValue) throw UsageError(flag + " takes no value");
            (flag == "--counters" ? o.slc.counters : o.allowOutsideAssets) = true;
            continue;
        }
        const auto handler = withValue.find(flag);
        if (handler == withValue.end()) throw UsageError("unknown option '" + args[i] + "'");
        if (!inlineValue) {
            if (i + 1 >= args.size()) throw UsageError(flag + ": missing value");
            value = args[++i];
        }
        handler->second(flag, value);
    }
    checkCombination(o, framesGiven);
    return o;
}

}  // namespace slcrender
