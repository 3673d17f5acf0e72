// A shader dump writes every program stage, preprocessed exactly as the driver receives it, to
// DIR/<label>_<n>.<stage>, for glslangValidator (the ShaderValidate test). Built twice, once per glkit copy:
// with SLC_DUMP_MODULE the module's programs (its inside, with a host decode function that starts from
// slcDefaultSurface), without it the engine's.
#ifdef SLC_DUMP_MODULE
#include "technique.h"
#else
#include "render/renderer.h"
#endif

#include <glkit/shader.h>

#include <cctype>
#include <fstream>
#include <iostream>

namespace {
namespace kit = GLKIT_NAMESPACE;

#ifdef SLC_DUMP_MODULE
const char* kName = "slc_module_shader_dump";
kit::ShaderLibrary library() {
    kit::ShaderLibrary out(slc::moduleShaderSources());
    out.add("slc/host_surface_decode.glsl",
            "SlcSurface slcDecodeSurface(ivec2 pixel) { return slcDefaultSurface(); }\n");
    out.add("slc/host_rsm_decode.glsl", slc::kStandardRsmDecodeGlsl);
    return out;
}
// Every program three times: as catalogued (the VPL records read from storage blocks), reading them in
// windows, and fetching the records as buffer texels (vpl_buffers.h: the usual path; with windows too in
// TiledGLTest's windowed frames, which Mesa compiles).
std::vector<kit::ProgramDesc> programs() {
    std::vector<kit::ProgramDesc> out = slc::moduleProgramCatalog();
    const std::size_t catalogue = out.size();
    for (std::size_t i = 0; i < catalogue; ++i) {
        kit::ProgramDesc windowed = out[i];
        windowed.define("SLC_VPL_WINDOWED", 1);
        windowed.label += " (VPL windows)";
        out.push_back(windowed);
    }
    for (std::size_t i = 0; i < catalogue; ++i) {
        kit::ProgramDesc texels = out[i];
        texels.define("SLC_VPL_TEXELS", 1);
        texels.label += " (VPL texels)";
        out.push_back(texels);
    }
    return out;
}
#else
const char* kName = "slc_engine_shader_dump";
kit::ShaderLibrary library() { return kit::ShaderLibrary(engine::engineShaderSources()); }
std::vector<kit::ProgramDesc> programs() { return engine::engineProgramCatalog(); }
#endif
}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: " << kName << " DIR\n";
        return 2;
    }
    const kit::ShaderLibrary shaders = library();
    int written = 0;
    for (const kit::ProgramDesc& desc : programs()) {
        std::string name = std::string(kName) + "_" + desc.label;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        const std::pair<const std::string*, const char*> stages[] = {
            {&desc.vertex, "vert"}, {&desc.geometry, "geom"}, {&desc.fragment, "frag"}, {&desc.compute, "comp"}};
        for (const auto& [path, extension] : stages) {
            if (path->empty()) continue;
            std::ofstream file(std::string(argv[1]) + "/" + name + "_" + std::to_string(written) + "." + extension);
            file << shaders.preprocess(*path, desc.defines).text;
            ++written;
        }
    }
    std::cout << written << " shader stages written\n";
    return written > 0 ? 0 : 1;
}
