// glkit shader library: GLSL sources embedded in the binary, `#include` resolution, `#define`
// permutations and lazily compiled, cached programs (compiled per user, like gl.h).
//
// Sources are keyed by their path under glsl/ ("common/slc_shared.glsl"). A program is compiled the first
// time a frame asks for it, so a run pays only for the programs it uses (llvmpipe's JIT costs 10 ms to 1 s
// per program).
#pragma once

#include <glkit/gl.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace GLKIT_NAMESPACE {

struct ShaderSource {
    const char* path;
    const char* text;
};

// One program: its stages by name (each path must end in its stage's extension: .vert, .geom, .frag,
// .comp, or construction throws std::invalid_argument), its #define permutation and its label.
class ProgramDesc {
public:
    static ProgramDesc computeStage(std::string path, std::string label);
    static ProgramDesc rasterStages(std::string vertex, std::string fragment, std::string label);
    ProgramDesc& withGeometryStage(std::string path);
    ProgramDesc& define(const std::string& name, int value);  // "#define NAME VALUE"

    std::string vertex, geometry, fragment, compute;  // paths under glsl/; empty = stage not used
    std::vector<std::string> defines;                 // "NAME VALUE"
    std::string label;

private:
    ProgramDesc() {}  // user-provided, so positional aggregate initialization cannot bypass the factories
};

// Throws std::invalid_argument when a stage's path does not end in that stage's extension, or no stage
// is set (ShaderLibrary::program checks every description it builds).
void validateStages(const ProgramDesc& desc);

class ShaderLibrary {
public:
    ShaderLibrary() = default;
    explicit ShaderLibrary(const std::vector<ShaderSource>& sources) { add(sources); }
    void add(const std::vector<ShaderSource>& sources);
    void add(const std::string& path, const std::string& text);  // adds or replaces one source
    bool has(const std::string& path) const { return mSources.count(path) != 0; }
    std::vector<std::string> paths() const;

    // The full text handed to the driver for one stage: #version, the defines, then the file with its
    // includes expanded once each (#line keeps file and line numbers; the legend maps file numbers to paths).
    struct Preprocessed {
        std::string text;
        std::vector<std::string> files;  // index = GLSL source-string number used in #line
    };
    Preprocessed preprocess(const std::string& path, const std::vector<std::string>& defines) const;

    // Compiles and links on first use; throws std::runtime_error with the driver's log, per file.
    const gl::Program& program(const ProgramDesc& desc);
    std::size_t compiledCount() const { return mPrograms.size(); }

private:
    void expand(const std::string& path, Preprocessed& out, std::vector<std::string>& stack) const;
    std::map<std::string, std::string> mSources;
    std::map<std::string, std::unique_ptr<gl::Program>> mPrograms;
};

}  // namespace GLKIT_NAMESPACE
