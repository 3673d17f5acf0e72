// libFuzzer target of the glTF loader: each input is written as a scene file (.glb when it starts with
// the binary container's magic, else .gltf) into a private folder and loaded. A clear std::exception is
// the expected answer to a broken file; a crash, a sanitizer report, a hang or an allocation past
// -rss_limit_mb is a finding. Buffers and images come from data: uris or files beside the scene (which the
// fuzzer cannot create), so the inputs also probe the asset confinement.
//
// Build and run (.ci/run does this for 60 s):
//   CC=clang CXX=clang++ cmake -S . -B build-fuzz -DSLC_FUZZ=ON
//   cmake --build build-fuzz --target slc_gltf_fuzzer
//   ./build-fuzz/tests/fuzz/slc_gltf_fuzzer -max_total_time=60 <scratch corpus> tests/fuzz/corpus
#include "scene/scene.h"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {
const std::string& folder() {
    static const std::string path = [] {
        char pattern[] = "/tmp/slc_gltf_fuzz_XXXXXX";
        const char* made = mkdtemp(pattern);
        if (!made) std::abort();
        return std::string(made);
    }();
    return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const std::string path = folder() + (binary ? "/scene.glb" : "/scene.gltf");
    {
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        file.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    }
    try {
        const engine::Scene scene = engine::loadGltf(path);
        (void)scene.triangleCount();
    } catch (const std::exception&) {
        // a named error: the loader's contract for a broken file
    }
    return 0;
}
