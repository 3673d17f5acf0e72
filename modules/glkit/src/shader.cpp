#include <glkit/shader.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace GLKIT_NAMESPACE {

namespace {
bool endsWith(const std::string& text, const char* suffix) {
    const std::size_t n = std::char_traits<char>::length(suffix);
    return text.size() >= n && text.compare(text.size() - n, n, suffix) == 0;
}
}  // namespace

void validateStages(const ProgramDesc& desc) {
    const struct {
        const std::string* path;
        const char* stage;
        const char* extension;
    } stages[] = {{&desc.vertex, "vertex", ".vert"},
                  {&desc.geometry, "geometry", ".geom"},
                  {&desc.fragment, "fragment", ".frag"},
                  {&desc.compute, "compute", ".comp"}};
    bool any = false;
    for (const auto& s : stages) {
        if (s.path->empty()) continue;
        any = true;
        if (!endsWith(*s.path, s.extension))
            throw std::invalid_argument("program '" + desc.label + "': '" + *s.path + "' given as its " + s.stage +
                                        " stage (a " + s.stage + " shader ends in " + s.extension + ")");
    }
    if (!any) throw std::invalid_argument("program '" + desc.label + "' has no stage");
    if (!desc.compute.empty() && !(desc.vertex.empty() && desc.geometry.empty() && desc.fragment.empty()))
        throw std::invalid_argument("program '" + desc.label + "' mixes a compute stage with raster stages");
    if (desc.compute.empty() && (desc.vertex.empty() || desc.fragment.empty()))
        throw std::invalid_argument("program '" + desc.label + "' needs both a vertex and a fragment stage");
}

ProgramDesc ProgramDesc::computeStage(std::string path, std::string label) {
    ProgramDesc desc;
    desc.compute = std::move(path);
    desc.label = std::move(label);
    validateStages(desc);
    return desc;
}

ProgramDesc ProgramDesc::rasterStages(std::string vertex, std::string fragment, std::string label) {
    ProgramDesc desc;
    desc.vertex = std::move(vertex);
    desc.fragment = std::move(fragment);
    desc.label = std::move(label);
    validateStages(desc);
    return desc;
}

ProgramDesc& ProgramDesc::withGeometryStage(std::string path) {
    geometry = std::move(path);
    validateStages(*this);
    return *this;
}

ProgramDesc& ProgramDesc::define(const std::string& name, int value) {
    defines.push_back(name + " " + std::to_string(value));
    return *this;
}

void ShaderLibrary::add(const std::vector<ShaderSource>& sources) {
    for (const ShaderSource& source : sources) add(source.path, source.text);
}

void ShaderLibrary::add(const std::string& path, const std::string& text) {
    mSources[path] = text;
    mPrograms.clear();  // a replaced source invalidates every program that may include it
}

std::vector<std::string> ShaderLibrary::paths() const {
    std::vector<std::string> out;
    for (const auto& entry : mSources) out.push_back(entry.first);
    return out;
}

void ShaderLibrary::expand(const std::string& path, Preprocessed& out, std::vector<std::string>& stack) const {
    const auto found = mSources.find(path);
    if (found == mSources.end()) {
        std::string chain;
        for (const std::string& s : stack) chain += s + " -> ";
        throw std::runtime_error("shader source not found: '" + path + "'" +
                                 (chain.empty() ? "" : " (included from " + chain + path + ")"));
    }
    // Each file is included once per stage, like #pragma once.
    if (std::find(out.files.begin(), out.files.end(), path) != out.files.end()) return;
    out.files.push_back(path);
    const std::size_t fileIndex = out.files.size() - 1;
    stack.push_back(path);
    std::istringstream lines(found->second);
    std::string line;
    int number = 0;
    out.text += "#line 1 " + std::to_string(fileIndex) + "\n";
    while (std::getline(lines, line)) {
        ++number;
        const std::size_t first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line.compare(first, 8, "#include") == 0) {
            const std::size_t open = line.find('"', first), close = line.rfind('"');
            if (open == std::string::npos || close <= open)
                throw std::runtime_error(path + ":" + std::to_string(number) + ": malformed #include");
            expand(line.substr(open + 1, close - open - 1), out, stack);
            out.text += "#line " + std::to_string(number + 1) + " " + std::to_string(fileIndex) + "\n";
            continue;
        }
        out.text += line + "\n";
    }
    stack.pop_back();
}

ShaderLibrary::Preprocessed ShaderLibrary::preprocess(const std::string& path,
                                                      const std::vector<std::string>& defines) const {
    Preprocessed out;
    out.text = "#version 450 core\n";
    for (const std::string& define : defines) out.text += "#define " + define + "\n";
    std::vector<std::string> stack;
    expand(path, out, stack);
    return out;
}

namespace {

std::string legend(const ShaderLibrary::Preprocessed& source) {
    std::string out = "  (source-string numbers: ";
    for (std::size_t i = 0; i < source.files.size(); ++i)
        out += (i ? ", " : "") + std::to_string(i) + " = " + source.files[i];
    return out + ")";
}

GLuint compileStage(GLenum stage, const ShaderLibrary::Preprocessed& source, const std::string& label) {
    const GLuint shader = glCreateShader(stage);
    const char* text = source.text.c_str();
    glShaderSource(shader, 1, &text, nullptr);
    glCompileShader(shader);
    GLint ok = 0;
    glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetShaderInfoLog(shader, length, nullptr, log.data());
        glDeleteShader(shader);
        throw std::runtime_error("compiling " + source.files.front() + " for program '" + label + "' failed:\n" + log +
                                 legend(source));
    }
    return shader;
}

}  // namespace

const gl::Program& ShaderLibrary::program(const ProgramDesc& desc) {
    std::string key = desc.vertex + "|" + desc.geometry + "|" + desc.fragment + "|" + desc.compute;
    for (const std::string& define : desc.defines) key += "|" + define;
    if (auto found = mPrograms.find(key); found != mPrograms.end()) return *found->second;

    validateStages(desc);
    const std::string label = desc.label.empty() ? key : desc.label;
    const GLuint program = glCreateProgram();
    std::vector<GLuint> shaders;
    try {
        const std::pair<GLenum, const std::string*> stages[] = {{GL_VERTEX_SHADER, &desc.vertex},
                                                                {GL_GEOMETRY_SHADER, &desc.geometry},
                                                                {GL_FRAGMENT_SHADER, &desc.fragment},
                                                                {GL_COMPUTE_SHADER, &desc.compute}};
        for (const auto& [stage, path] : stages) {
            if (path->empty()) continue;
            shaders.push_back(compileStage(stage, preprocess(*path, desc.defines), label));
            glAttachShader(program, shaders.back());
        }
    } catch (...) {
        for (GLuint shader : shaders) glDeleteShader(shader);
        glDeleteProgram(program);
        throw;
    }
    glLinkProgram(program);
    for (GLuint shader : shaders) {
        glDetachShader(program, shader);
        glDeleteShader(shader);
    }
    GLint ok = 0;
    glGetProgramiv(program, GL_LINK_STATUS, &ok);
    if (!ok) {
        GLint length = 0;
        glGetProgramiv(program, GL_INFO_LOG_LENGTH, &length);
        std::string log(std::size_t(std::max(length, 1)), '\0');
        glGetProgramInfoLog(program, length, nullptr, log.data());
        glDeleteProgram(program);
        throw std::runtime_error("linking program '" + label + "' failed:\n" + log);
    }
    auto stored = std::make_unique<gl::Program>(program, label);
    const gl::Program& result = *stored;
    mPrograms.emplace(key, std::move(stored));
    return result;
}

}  // namespace GLKIT_NAMESPACE
