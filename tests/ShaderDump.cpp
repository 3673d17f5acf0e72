// slc_shader_dump DIR: writes every program stage of the engine and the module, preprocessed exactly as the
// driver receives it, to DIR/<label>.<stage>, for glslangValidator (the ShaderValidate test).
#include "render/renderer.h"

#include <slc/shader.h>

#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: slc_shader_dump DIR\n";
        return 2;
    }
    slc::ShaderLibrary library(slc::moduleShaderSources());
    library.add(engine::engineShaderSources());
    for (const slc::ShaderSource& s : engine::engineShaderSources())
        if (std::string(s.path) == "engine/engine_surface_decode.glsl") library.add("slc/host_surface_decode.glsl", s.text);
    std::vector<slc::ProgramDesc> programs = slc::moduleProgramCatalog();
    for (const slc::ProgramDesc& desc : engine::engineProgramCatalog()) programs.push_back(desc);
    int written = 0;
    for (const slc::ProgramDesc& desc : programs) {
        std::string name = desc.label;
        for (char& c : name)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        const std::pair<const std::string*, const char*> stages[] = {
            {&desc.vertex, "vert"}, {&desc.geometry, "geom"}, {&desc.fragment, "frag"}, {&desc.compute, "comp"}};
        for (const auto& [path, extension] : stages) {
            if (path->empty()) continue;
            std::ofstream file(std::string(argv[1]) + "/" + name + "_" + std::to_string(written) + "." + extension);
            file << library.preprocess(*path, desc.defines).text;
            ++written;
        }
    }
    std::cout << written << " shader stages written\n";
    return written > 0 ? 0 : 1;
}
