// End-to-end tests of the slc_render binary: exit codes, the files it writes, and the same image from the
// EGL and OSMesa back ends; and of slc_bench --scaling's results file.
#include "io/image_io.h"

#include <gtest/gtest.h>
#include <slc/slc.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace {

namespace fs = std::filesystem;

int runCli(const std::string& args) {
    const std::string command = std::string(SLC_RENDER_PATH) + " " + args + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs a shell `command`, what it writes to stdout appended to `text`; its exit status, or -1 when it did
// not start or did not exit.
int runCapturing(const std::string& command, std::string& text) {
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return -1;
    char buffer[512];
    while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) text.append(buffer, n);
    const int status = pclose(pipe);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path scratch(const std::string& name) {
    const fs::path dir = fs::temp_directory_path() / "slc_cli_test";
    fs::create_directories(dir);
    return dir / name;
}

// slc_bench --scaling writes one row per (scene, sites, cull mode) with the scaling fields the benchmark
// report reads, and its numbers are consistent: culling and shading are parts of cull_shade, which is part
// of the module's frame; true positives are positives.
TEST(CliGLTest, BenchScalingWritesARowPerConfiguration) {
#ifndef SLC_BENCH_PATH
    GTEST_SKIP() << "slc_bench is not built (no Google Benchmark)";
#else
    const fs::path results = scratch("scaling.jsonl");
    fs::remove(results);
    const std::string command = std::string(SLC_BENCH_PATH) +
                                " --scaling --scenes caustic --sites 1024,4096 --size 64x48 "
                                "--frames 1 --results " +
                                results.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    std::ifstream in(results);
    std::string line;
    int rows = 0;
    while (std::getline(in, line)) {
        const nlohmann::json row = nlohmann::json::parse(line);
        for (const char* key :
             {"scene", "sites", "cull_mode", "cull_ms", "shade_ms", "positives", "true_positives", "evaluations",
              "cull_shade_ms", "vpl_generation_ms", "filter_ms", "module_ms", "gl_renderer"})
            ASSERT_TRUE(row.contains(key)) << key << " in " << line;
        EXPECT_EQ(row["scene"], "caustic");
        EXPECT_TRUE(row["cull_mode"] == "hierarchical" || row["cull_mode"] == "flat");
        const double cullShade = row["cull_shade_ms"];
        // The parts are timed inside cull_shade (1 % for the timer's own rounding).
        EXPECT_LE(row["cull_ms"].get<double>() + row["shade_ms"].get<double>(), cullShade * 1.01 + 0.01) << line;
        EXPECT_LE(cullShade, row["module_ms"].get<double>()) << line;
        EXPECT_LE(row["true_positives"].get<double>(), row["positives"].get<double>()) << line;
        EXPECT_GT(row["positives"].get<double>(), 0.0) << line;
        ++rows;
    }
    EXPECT_EQ(rows, 4);
#endif
}

TEST(CliGLTest, UsageErrorsExitWithTwo) {
    EXPECT_EQ(runCli("--no-such-flag"), 2);
    EXPECT_EQ(runCli("--size 0x-3"), 2);
    EXPECT_EQ(runCli("--method"), 2);
    EXPECT_EQ(runCli("--help"), 0);
}

TEST(CliGLTest, RuntimeErrorsExitWithOne) {
    EXPECT_EQ(runCli("--scene no_such_scene --size 16x16"), 1);
    EXPECT_EQ(runCli("--size 16x16 --vpls 64 --png /nonexistent/dir/x.png"), 1);
}

TEST(CliGLTest, WritesImagesAndStats) {
    const fs::path exr = scratch("room.exr"), png = scratch("room.png"), stats = scratch("room.json"),
                   gbuffer = scratch("room_g.exr"), indirect = scratch("room_i.exr"), vpls = scratch("vpls.json");
    ASSERT_EQ(runCli("--size 64x36 --vpls 1024 --rsm-size 64 --shadow-size 256 --out " + exr.string() + " --png " +
                     png.string() + " --stats " + stats.string() + " --gbuffer " + gbuffer.string() + " --indirect " +
                     indirect.string() + " --dump-vpls " + vpls.string() + " --frames 2"),
              0);
    const engine::ImageF image = engine::readExr(exr.string());
    EXPECT_EQ(image.width, 64);
    EXPECT_EQ(image.height, 36);
    double sum = 0.0;
    for (float v : image.pixels) {
        ASSERT_TRUE(std::isfinite(v));
        sum += v;
    }
    EXPECT_GT(sum, 0.0) << "black image";
    EXPECT_GT(fs::file_size(png), 100u);
    const engine::ImageF g = engine::readExr(gbuffer.string());
    for (const char* name : {"P.X", "P.Y", "P.Z", "N.X", "N.Y", "N.Z", "albedo.R", "albedo.G", "albedo.B", "roughness",
                             "metallic", "mask", "F0.R", "F0.G", "F0.B"})
        EXPECT_GE(engine::channelIndex(g, name), 0) << name;
    std::ifstream file(stats);
    const nlohmann::json j = nlohmann::json::parse(file);
    for (const char* key : {"scene", "size", "backend", "gl_renderer", "timing_clock", "passes_ms", "method", "vpls",
                            "diffuse_vpls", "glossy_vpls", "delta", "seed", "vpl_seed", "interleave", "skipped_passes"})
        EXPECT_TRUE(j.contains(key)) << key;
    for (const char* pass : {"gbuffer", "shadow", "rsm", "vpl_generation", "cull_shade", "total"})
        EXPECT_TRUE(j["passes_ms"].contains(pass)) << pass;
    EXPECT_EQ(j["timing_clock"], "finish");  // llvmpipe
    ASSERT_TRUE(j.contains("load_ms"));
    EXPECT_GE(j["load_ms"].get<double>(), 0.0);
    EXPECT_EQ(j["vpls"], 1024);
    // Each setting has its own key (the glossy VPLs' lobe setting once shared "glossy_vpls" with their count,
    // and the count won).
    EXPECT_EQ(j["glossy_vpl_lobes"], "patch");
    EXPECT_EQ(j["site_sampling"], slc::toString(slc::Settings{}.siteSampling));
    EXPECT_EQ(j["filter_edge"], "plane");
    std::ifstream vplFile(vpls);
    const nlohmann::json dump = nlohmann::json::parse(vplFile);
    EXPECT_EQ(dump["vpls"].size(), std::size_t(j["diffuse_vpls"].get<int>() + j["glossy_vpls"].get<int>()));
    for (const auto& v : dump["vpls"]) {
        for (const char* key :
             {"kind", "position", "normal", "wi", "flux", "albedo", "f0", "roughness", "xi", "r", "center"})
            ASSERT_TRUE(v.contains(key)) << key;
        ASSERT_TRUE(v["kind"] == "glossy" ? v.contains("axis") && v.contains("a") && v.contains("b")
                                          : v.contains("radius"));
    }
}

TEST(CliGLTest, EglAndOsmesaGiveTheSameImage) {
    const fs::path egl = scratch("egl.exr"), osmesa = scratch("osmesa.exr");
    const std::string common = " --size 96x54 --vpls 1024 --rsm-size 128 --shadow-size 512 --out ";
    ASSERT_EQ(runCli("--backend egl" + common + egl.string()), 0);
    ASSERT_EQ(runCli("--backend osmesa" + common + osmesa.string()), 0);
    const engine::ImageF a = engine::readExr(egl.string()), b = engine::readExr(osmesa.string());
    ASSERT_EQ(a.pixels.size(), b.pixels.size());
    float peak = 0.0f, worst = 0.0f;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        peak = std::max(peak, std::abs(a.pixels[i]));
        worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
    }
    ASSERT_GT(peak, 0.0f);
    EXPECT_LE(worst, 1e-3f * peak);  // the same llvmpipe under both: expect identical bits, allow 1e-3 of the peak
}

// --glossy-receivers off is the flag absent, bit for bit; with it on (filter off), --indirect is
// (ρ/π)·E + L_s, so --indirect minus --indirect-specular is the image without glossy receivers up to the
// rounding of one float addition and subtraction (an ulp of the sum: 2^-23 of it, asserted at 2^-22).
TEST(CliGLTest, AFlaglessRenderTracesShadowRays) {
    // slc_render's default is the visible image: stochastic shadow rays (engine::kSampleVisibility).
    const fs::path flagless = scratch("vis_default.exr"), rays = scratch("vis_rays.exr"), off = scratch("vis_off.exr"),
                   stats = scratch("vis_default.json");
    const std::string common = " --scene room --size 64x36 --vpls 1024 --rsm-size 128 --shadow-size 512";
    ASSERT_EQ(runCli(common + " --indirect " + flagless.string() + " --stats " + stats.string()), 0);
    ASSERT_EQ(runCli(common + " --visibility rays --indirect " + rays.string()), 0);
    ASSERT_EQ(runCli(common + " --visibility off --indirect " + off.string()), 0);
    EXPECT_EQ(engine::readExr(flagless.string()).pixels, engine::readExr(rays.string()).pixels);
    EXPECT_NE(engine::readExr(flagless.string()).pixels, engine::readExr(off.string()).pixels);
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_EQ(j["visibility"]["mode"], "rays");
    EXPECT_EQ(j["visibility"]["ray_threshold"], slc::kDefaultVisibilityRayThreshold);
}

TEST(CliGLTest, GlossyReceiversAddTheirSpecularAndNothingElse) {
    const fs::path absent = scratch("gr_absent.exr"), off = scratch("gr_off.exr"), on = scratch("gr_on.exr"),
                   specular = scratch("gr_specular.exr"), absentFinal = scratch("gr_absent_final.exr"),
                   offFinal = scratch("gr_off_final.exr");
    // Exact visibility: with the default `rays` the shadow rays' roulette weighs each VPL by the receiver's
    // lobe too (docs/visibility.md), so glossy receivers change which VPLs E traces, by design.
    const std::string common =
        " --scene room --size 96x54 --vpls 2048 --rsm-size 128 --shadow-size 512 --filter off --visibility exact";
    ASSERT_EQ(runCli(common + " --indirect " + absent.string() + " --out " + absentFinal.string()), 0);
    ASSERT_EQ(runCli(common + " --glossy-receivers off --indirect " + off.string() + " --out " + offFinal.string()), 0);
    ASSERT_EQ(runCli(common + " --glossy-receivers on --indirect " + on.string() + " --indirect-specular " +
                     specular.string()),
              0);
    const engine::ImageF a = engine::readExr(absent.string()), b = engine::readExr(off.string());
    const engine::ImageF af = engine::readExr(absentFinal.string()), bf = engine::readExr(offFinal.string());
    EXPECT_EQ(a.pixels, b.pixels);
    EXPECT_EQ(af.pixels, bf.pixels);
    const engine::ImageF withSpecular = engine::readExr(on.string()), s = engine::readExr(specular.string());
    ASSERT_EQ(withSpecular.pixels.size(), a.pixels.size());
    ASSERT_EQ(s.pixels.size(), a.pixels.size());
    int differing = 0;
    double specularSum = 0.0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        specularSum += s.pixels[i];
        const float rest = withSpecular.pixels[i] - s.pixels[i];
        differing += std::abs(rest - a.pixels[i]) > std::abs(withSpecular.pixels[i]) * 0x1p-22f ? 1 : 0;
    }
    EXPECT_GT(specularSum, 0.0) << "no L_s";
    EXPECT_EQ(differing, 0) << "values where --indirect minus --indirect-specular is not the image without them";

    // --receiver-roulette on: the stats say so and name the scale room's glossy floor raised the ranges by;
    // L_s keeps its mean (unbiased) but not its bits.
    const fs::path aware = scratch("gr_aware.exr"), stats = scratch("gr_aware.json");
    ASSERT_EQ(runCli(common + " --glossy-receivers on --receiver-roulette on --indirect-specular " + aware.string() +
                     " --stats " + stats.string()),
              0);
    std::ifstream in(stats);
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_TRUE(j.at("receiver_roulette").get<bool>());
    EXPECT_GT(j.at("range_scale").get<double>(), 1.0);
    EXPECT_NE(engine::readExr(aware.string()).pixels, s.pixels) << "the receiver-aware roulette changed nothing";
}

// --min-distance: the stats name the clamp and the share of E it removed (a frame rendered again without
// it, same seeds), and the image loses that energy; without the flag both keys read 0.
TEST(CliGLTest, MinDistanceReportsTheEnergyItRemoves) {
    const std::string common = " --scene room --size 96x54 --vpls 2048 --rsm-size 128 --shadow-size 512";
    const fs::path plain = scratch("md_plain.exr"), clamped = scratch("md_clamped.exr"),
                   plainStats = scratch("md_plain.json"), clampedStats = scratch("md_clamped.json");
    ASSERT_EQ(runCli(common + " --indirect " + plain.string() + " --stats " + plainStats.string()), 0);
    // 0.1 m: with 32 VPLs a class at 96 × 54 (pixels of about 4 cm), a smaller clamp may find no receiver of a
    // VPL's class inside it, and then removes nothing (0.05 m did so at one class layout, 0.25 % at another).
    ASSERT_EQ(
        runCli(common + " --min-distance 0.1 --indirect " + clamped.string() + " --stats " + clampedStats.string()), 0);
    auto statsOf = [](const fs::path& path) {
        std::ifstream in(path);
        return nlohmann::json::parse(in);
    };
    const nlohmann::json p = statsOf(plainStats), c = statsOf(clampedStats);
    EXPECT_EQ(p.at("min_distance").get<double>(), 0.0);
    EXPECT_EQ(p.at("min_distance_removed").get<double>(), 0.0);
    EXPECT_FLOAT_EQ(float(c.at("min_distance").get<double>()), 0.1f);
    const double removed = c.at("min_distance_removed").get<double>();
    // The share the stats name is the share the image lost: --indirect is (ρ/π)·E, so the shares agree
    // only up to the albedo's weighting; both must be clearly positive and below 1.
    double sumPlain = 0.0, sumClamped = 0.0;
    for (float v : engine::readExr(plain.string()).pixels) sumPlain += v;
    for (float v : engine::readExr(clamped.string()).pixels) sumClamped += v;
    EXPECT_GT(removed, 1e-3);
    EXPECT_LT(removed, 1.0);
    EXPECT_GT(1.0 - sumClamped / sumPlain, 1e-3);
}

// A full disk (here: `ulimit -f 0` with SIGXFSZ ignored, so every write fails with EFBIG) is exit 1 with
// the path named, and leaves neither the output nor a temporary file behind, for every output flag.
TEST(CliGLTest, FailedWritesExitWithOneAndLeaveNoFile) {
    std::signal(SIGXFSZ, SIG_DFL);  // what a shell gives a program: the signal's default, which kills
    const fs::path dir = fs::temp_directory_path() / "slc_cli_full_disk";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const std::pair<const char*, const char*> outputs[] = {
        {"--out", "o.exr"},      {"--png", "p.png"},        {"--stats", "s.json"}, {"--gbuffer", "g.exr"},
        {"--indirect", "i.exr"}, {"--dump-vpls", "v.json"}, {"--heatmap", "h.png"}};
    for (const auto& [flag, name] : outputs) {
        const fs::path path = dir / name;
        // The messages go through a pipe: the file-size limit would stop a log file too. SIGXFSZ is as the
        // test found it for the child, not ignored by the test: slc_render itself must turn it into an error.
        const std::string command = "bash -c \"ulimit -f 0; exec " + std::string(SLC_RENDER_PATH) +
                                    " --size 32x24 --vpls 256 --rsm-size 32 --shadow-size 64 " + flag + " " +
                                    path.string() + "\" 2>&1";
        std::string text;
        EXPECT_EQ(runCapturing(command, text), 1) << flag << ": " << text;
        EXPECT_NE(text.find(path.string()), std::string::npos) << flag << ": " << text;
        EXPECT_EQ(text.find("wrote"), std::string::npos) << flag << ": " << text;
        for (const auto& entry : fs::directory_iterator(dir)) ADD_FAILURE() << flag << " left " << entry.path();
    }
}

// --camera and --light replace the loader's line about what the file gave: the log said "camera: none in
// the file" beside "camera: from --camera", and the default light's line before "light: from --light".
TEST(CliGLTest, OverriddenCameraAndLightReplaceTheLoadersLines) {
    const std::string command = std::string(SLC_RENDER_PATH) + " --scene " + SLC_TEST_SCENES +
                                "/Box/glTF-Embedded/Box.gltf --size 32x24 --vpls 256 --rsm-size 32 --shadow-size 64"
                                " --camera 0,0,3,0,0,-1 --light spot,0,2,2,0,-1,-1,1,1,1,10 2>&1";
    std::string text;
    ASSERT_EQ(runCapturing(command, text), 0) << text;
    EXPECT_NE(text.find("camera: from --camera"), std::string::npos) << text;
    EXPECT_NE(text.find("light: from --light"), std::string::npos) << text;
    EXPECT_EQ(text.find("camera: none in the file"), std::string::npos) << text;
    EXPECT_EQ(text.find("default spot light"), std::string::npos) << text;
}

}  // namespace

namespace {
std::vector<char> bytesOf(const fs::path& path) {
    std::ifstream in(path, std::ios::binary);
    return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}
std::string textOf(const fs::path& path) {
    const std::vector<char> bytes = bytesOf(path);
    return std::string(bytes.begin(), bytes.end());
}

// Runs slc_render with `args`, its stdout and stderr returned in `text`; the exit status returned.
int runCliCapturing(const std::string& args, std::string& text) {
    return runCapturing(std::string(SLC_RENDER_PATH) + " " + args + " 2>&1", text);
}

// A run that cannot write one output replaces none: `--out o.exr --png nodir/p.png` replaced o.exr and then
// failed. Every output is now checked before rendering, so the error comes first and o.exr is untouched.
TEST(CliGLTest, ARunThatCannotWriteOneOutputReplacesNone) {
    const fs::path dir = scratch("all_or_none");
    fs::remove_all(dir);
    fs::create_directories(dir);
    { std::ofstream(dir / "o.exr") << "old"; }
    std::string text;
    EXPECT_EQ(runCliCapturing("--size 32x24 --vpls 256 --rsm-size 16 --shadow-size 64 --out " +
                                  (dir / "o.exr").string() + " --png " + (dir / "nodir" / "p.png").string(),
                              text),
              1)
        << text;
    EXPECT_NE(text.find((dir / "nodir" / "p.png").string()), std::string::npos) << text;
    EXPECT_EQ(text.find("slc_render: light"), std::string::npos)
        << "the scene was loaded before the outputs were checked: " << text;
    EXPECT_EQ(textOf(dir / "o.exr"), "old");
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++entries;
    EXPECT_EQ(entries, 1u) << "a temporary was left behind";
}

// As root, `--stats /dev/null --png /dev/stdout` turned the null device into a regular file and replaced the
// symlink by a file. Here a null device node and a symlink in a scratch folder (never the machine's /dev):
// the device stays a device, the link a link, and the link's target holds the PNG.
TEST(CliGLTest, DevicesAndSymlinksStayWhatTheyAre) {
    if (::geteuid() != 0) GTEST_SKIP() << "mknod needs root";
    const fs::path dir = scratch("devices");
    fs::remove_all(dir);
    fs::create_directories(dir);
    ASSERT_EQ(::mknod((dir / "null").c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
    fs::create_symlink("target.png", dir / "link.png");
    std::string text;
    ASSERT_EQ(runCliCapturing("--size 32x24 --vpls 256 --rsm-size 16 --shadow-size 64 --stats " +
                                  (dir / "null").string() + " --png " + (dir / "link.png").string(),
                              text),
              0)
        << text;
    EXPECT_TRUE(fs::is_character_file(dir / "null"));
    EXPECT_NE(text.find("wrote stats: " + (dir / "null").string() + " (written in place: a character device)"),
              std::string::npos)
        << text;
    EXPECT_TRUE(fs::is_symlink(dir / "link.png"));
    EXPECT_EQ(textOf(dir / "target.png").substr(1, 3), "PNG");
}

}  // namespace

// A 3-frame --path with accumulation writes each image output once per frame (the patterns), and the
// stats' per_frame the frames' passes and temporal state: frame 0 starts the history, 1 and 2 keep it
// (the light moves 1 cm a frame, so the gradient test runs); the first frame is the one without
// accumulation, bit for bit.
TEST(CliGLTest, APathWritesEveryFrameAndItsTemporalState) {
    const fs::path path = scratch("path.json"), stats = scratch("path_stats.json");
    {
        std::ofstream out(path);
        out << R"({"frames": 3, "keys": [{"frame": 0, "light": "spot,-0.9,2.85,1.2,0.31,-0.8,-0.5,1,1,1,30"},
                                          {"frame": 2, "light": "spot,-0.88,2.85,1.2,0.31,-0.8,-0.5,1,1,1,30"}]})";
    }
    for (int f = 0; f < 3; ++f) fs::remove(scratch("path_f" + std::to_string(f) + ".png"));
    const std::string common = "--size 48x32 --vpls 1024 --rsm-size 64 --shadow-size 256 ";
    ASSERT_EQ(
        runCli(common + "--temporal accumulate --path " + path.string() + " --png " + scratch("path_f%d.png").string() +
               " --indirect " + scratch("path_i%02d.exr").string() + " --stats " + stats.string()),
        0);
    for (int f = 0; f < 3; ++f) {
        EXPECT_GT(fs::file_size(scratch("path_f" + std::to_string(f) + ".png")), 100u) << f;
        EXPECT_EQ(engine::readExr(scratch("path_i0" + std::to_string(f) + ".exr").string()).width, 48) << f;
    }
    std::ifstream file(stats);
    const nlohmann::json j = nlohmann::json::parse(file);
    ASSERT_EQ(j["per_frame"].size(), 3u);
    EXPECT_EQ(j["frames"], 3);
    for (int f = 0; f < 3; ++f) {
        const nlohmann::json& frame = j["per_frame"][std::size_t(f)];
        EXPECT_EQ(frame["frame"], f);
        EXPECT_TRUE(frame["passes_ms"].contains("temporal"));
        EXPECT_TRUE(frame.contains("skipped_passes"));
        const nlohmann::json& t = frame["temporal"];
        EXPECT_EQ(t["mode"], "accumulate");
        EXPECT_EQ(t["kept"], f > 0) << f;
        EXPECT_EQ(t["gradient_test"], f > 0) << f;
        for (const char* key :
             {"reset", "history_frames", "rejected_share", "history_bytes_per_pixel", "history_cap", "change"})
            EXPECT_TRUE(t.contains(key)) << key;
    }
    EXPECT_EQ(j["per_frame"][0]["temporal"]["reset"], "frame index");  // the warm-up frame joined nothing
    EXPECT_EQ(j["per_frame"][0]["temporal"]["history_frames"], 1.0);
    // E's history (80 B) and its glossy VPLs' part's (48 B: split kinds at the default K_g = 4 of K = 8).
    EXPECT_EQ(j["temporal"]["history_bytes_per_pixel"], 128.0);

    const fs::path off = scratch("path_off.exr"), on = scratch("path_on.exr");
    ASSERT_EQ(runCli(common + "--indirect " + off.string()), 0);
    ASSERT_EQ(runCli(common + "--temporal accumulate --frames 1 --indirect " + on.string()), 0);
    EXPECT_EQ(bytesOf(off), bytesOf(on)) << "--frames 1 --temporal accumulate is not the frame without accumulation";
}

// A scene whose path is not UTF-8 (Latin-1 'é', a valid Linux name): the stats hold U+FFFD for the byte
// instead of failing the run after the images were written (nlohmann's dump threw type_error 316).
TEST(CliGLTest, AStatsFileNamesANonUtf8SceneWithReplacementCharacters) {
    const fs::path folder = scratch("lat\xe9");
    fs::create_directories(folder);
    const fs::path scene = folder / "Bo\xe9.gltf", stats = scratch("latin1_stats.json"), out = scratch("latin1.exr");
    fs::copy_file(fs::path(SLC_TEST_SCENES) / "Box" / "glTF-Embedded" / "Box.gltf", scene,
                  fs::copy_options::overwrite_existing);
    ASSERT_EQ(
        runCli("--scene '" + scene.string() + "' --size 32x24 --vpls 256 --rsm-size 16 --shadow-size 64 --stats " +
               stats.string() + " --out " + out.string()),
        0);
    std::ifstream file(stats);
    const nlohmann::json j = nlohmann::json::parse(file);
    EXPECT_NE(j["scene"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos) << j["scene"];
}

// slc_bench --visibility-curve writes a row for off, for rays at each threshold and for exact, and their
// numbers hold what the estimator says: on the doorway scene, where V = 1 lights the far room, off is far
// from the visible truth and exact near it (measured at this size: mad 1.8 against 0.29); the rays a pixel
// fall as τ grows and stay below exact's.
TEST(CliGLTest, BenchVisibilityCurveHasARowPerModeAndTheRaysFallWithTau) {
#ifndef SLC_BENCH_PATH
    GTEST_SKIP() << "slc_bench is not built (no Google Benchmark)";
#else
    const fs::path results = scratch("visibility_curve.jsonl");
    fs::remove(results);
    const std::string command =
        std::string(SLC_BENCH_PATH) + " --visibility-curve --scenes " +
        (fs::path(SLC_TEST_SCENES) / "TwoRooms/TwoRoomsDoorway.gltf").string() +
        " --size 48x27 --thresholds 1,8 --vpl-sets 1 --accumulated-frames 2 --truth-sets 4 --commit test --results " +
        results.string() + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0);
    std::ifstream in(results);
    std::vector<nlohmann::json> rows;
    for (std::string line; std::getline(in, line);) rows.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(rows.size(), 4u);
    const char* modes[] = {"off", "rays", "rays", "exact"};
    for (std::size_t i = 0; i < rows.size(); ++i) {
        EXPECT_EQ(rows[i]["mode"], modes[i]);
        for (const char* key : {"frame_ms", "mad", "mad_accumulated"})
            ASSERT_TRUE(rows[i].contains(key) && std::isfinite(rows[i][key].get<double>())) << key << rows[i].dump();
    }
    EXPECT_EQ(rows[1]["ray_threshold"], 1.0);
    EXPECT_EQ(rows[2]["ray_threshold"], 8.0);
    EXPECT_GT(rows[1]["rays_per_pixel"].get<double>(), rows[2]["rays_per_pixel"].get<double>());
    EXPECT_GT(rows[3]["rays_per_pixel"].get<double>(), rows[1]["rays_per_pixel"].get<double>());
    EXPECT_GT(rows[2]["rays_per_pixel"].get<double>(), 0.0);
    EXPECT_GT(rows[0]["mad"].get<double>(), 3.0 * rows[3]["mad"].get<double>());
#endif
}

// slc_bench trusted its cache: a cached target of another size segfaulted and one holding a NaN gave
// errors of null or 0 with exit 0. Each is now rendered again: the second sweep over a damaged cache
// gives the first sweep's errors.
TEST(CliGLTest, BenchRendersDamagedCachedTargetsAgain) {
#ifndef SLC_BENCH_PATH
    GTEST_SKIP() << "slc_bench is not built (no Google Benchmark)";
#else
    const fs::path out = scratch("bench_cache");
    fs::remove_all(out);
    auto sweep = [&](const std::string& name) {
        const fs::path results = out / (name + ".jsonl");
        const std::string command = std::string(SLC_BENCH_PATH) +
                                    " --sweep --scenes caustic --sizes 48x27 --sites 1024 "
                                    "--methods tiled --interleaves 2 --frames 1 --bias-seeds 2 --converged-sites 1024 "
                                    "--converged-rsm-size 64 --commit test --out " +
                                    out.string() + " --results " + results.string() + " > /dev/null 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0) << name;
        std::ifstream in(results);
        std::string line;
        std::getline(in, line);
        return nlohmann::json::parse(line);
    };
    const nlohmann::json first = sweep("first");
    int damaged = 0;
    for (const auto& entry : fs::directory_iterator(out / "cache")) {
        const std::string name = entry.path().filename().string();
        if (name.find("-E.exr") == std::string::npos) continue;
        engine::ImageF bad;
        bad.channels = 3;
        bad.channelNames = {"R", "G", "B"};
        if (name.rfind("reference", 0) == 0) {
            bad.width = bad.height = 4;  // another size
            bad.pixels.assign(4 * 4 * 3, 1.0f);
        } else {
            bad.width = 48;  // the right size, with a NaN
            bad.height = 27;
            bad.pixels.assign(48 * 27 * 3, 1.0f);
            bad.pixels[5] = std::numeric_limits<float>::quiet_NaN();
        }
        engine::writeExr(entry.path().string(), bad);
        ++damaged;
    }
    ASSERT_GE(damaged, 2) << "no cached targets to damage";
    const nlohmann::json second = sweep("second");
    for (const char* key : {"err_a_E_relmse", "err_a1_E_relmse", "err_b_E_relmse"}) {
        ASSERT_TRUE(second.contains(key) && second[key].is_number()) << key << ": " << second.dump();
        EXPECT_EQ(second[key].get<double>(), first[key].get<double>()) << key;
    }
#endif
}

// --size 16384x16384 passed the parser, allocated 6.2 GB and failed at "framebuffer 'gbuffer' is
// incomplete": the frame's memory is checked against engine::kFrameMemoryBudget (and the GL limits)
// before anything is allocated, and the error names the budget.
TEST(CliGLTest, AFrameBeyondTheMemoryBudgetIsRefusedUpFront) {
    const fs::path log = scratch("huge_size.log");
    const std::string command = std::string(SLC_RENDER_PATH) + " --size 16384x16384 > " + log.string() + " 2>&1";
    const int status = std::system(command.c_str());
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 1);
    std::ifstream in(log);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("kFrameMemoryBudget"), std::string::npos) << text;
    EXPECT_EQ(text.find("incomplete"), std::string::npos) << text;
}
