#include "host_code.h"

#include <cctype>

namespace slc::detail {

namespace {

bool isIdentifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::vector<std::string> identifiers(const std::string& line) {
    std::vector<std::string> out;
    for (std::size_t i = 0; i < line.size();) {
        const bool start = isIdentifierChar(line[i]) && !std::isdigit(static_cast<unsigned char>(line[i]));
        const std::size_t first = i;
        if (!isIdentifierChar(line[i])) {
            ++i;
            continue;
        }
        while (i < line.size() && isIdentifierChar(line[i])) ++i;  // a number with its suffix ("0u") is skipped whole
        if (start) out.push_back(line.substr(first, i - first));
    }
    return out;
}

// The declared name of a resource as GL lists it: "a[0]" and "s.member" are a and s.
std::string baseName(const std::string& name) {
    const std::size_t end = name.find_first_of("[.");
    return end == std::string::npos ? name : name.substr(0, end);
}

std::string resourceName(GLuint program, GLenum interface, GLuint index) {
    const GLenum property = GL_NAME_LENGTH;
    GLint length = 0;
    glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &length);
    std::string name(std::size_t(std::max(length, 1)), '\0');
    GLsizei written = 0;
    glGetProgramResourceName(program, interface, index, GLsizei(name.size()), &written, name.data());
    name.resize(std::size_t(written));
    return name;
}

GLint property(GLuint program, GLenum interface, GLuint index, GLenum which) {
    GLint value = -1;
    glGetProgramResourceiv(program, interface, index, 1, &which, 1, nullptr, &value);
    return value;
}

bool isImageType(GLint type) { return type >= GL_IMAGE_1D && type <= GL_UNSIGNED_INT_IMAGE_2D_MULTISAMPLE_ARRAY; }
bool isSamplerType(GLint type) {
    return (type >= GL_SAMPLER_1D && type <= GL_SAMPLER_2D_RECT_SHADOW) ||
           (type >= GL_SAMPLER_1D_ARRAY && type <= GL_UNSIGNED_INT_SAMPLER_BUFFER &&
            (type < GL_UNSIGNED_INT_VEC2 || type > GL_UNSIGNED_INT_VEC4)) ||  // uvec2..4 sit inside that range
           (type >= GL_SAMPLER_CUBE_MAP_ARRAY && type <= GL_UNSIGNED_INT_SAMPLER_CUBE_MAP_ARRAY) ||
           (type >= GL_SAMPLER_2D_MULTISAMPLE && type <= GL_UNSIGNED_INT_SAMPLER_2D_MULTISAMPLE_ARRAY);
}

// One resource of a program, as the message names it.
struct Resource {
    std::string name, kind;  // kind: "storage block", "uniform block", "image", "sampler", "uniform"
    GLint binding = -1;      // buffer binding or unit; -1 for a plain uniform
};

std::vector<Resource> resources(GLuint program) {
    std::vector<Resource> out;
    for (GLenum interface : {GLenum(GL_SHADER_STORAGE_BLOCK), GLenum(GL_UNIFORM_BLOCK)}) {
        GLint count = 0;
        glGetProgramInterfaceiv(program, interface, GL_ACTIVE_RESOURCES, &count);
        for (GLint i = 0; i < count; ++i)
            out.push_back({baseName(resourceName(program, interface, GLuint(i))),
                           interface == GL_SHADER_STORAGE_BLOCK ? "storage block" : "uniform block",
                           property(program, interface, GLuint(i), GL_BUFFER_BINDING)});
    }
    GLint count = 0;
    glGetProgramInterfaceiv(program, GL_UNIFORM, GL_ACTIVE_RESOURCES, &count);
    for (GLint i = 0; i < count; ++i) {
        if (property(program, GL_UNIFORM, GLuint(i), GL_BLOCK_INDEX) != -1) continue;  // a block's member
        Resource r{baseName(resourceName(program, GL_UNIFORM, GLuint(i))), "uniform", -1};
        const GLint type = property(program, GL_UNIFORM, GLuint(i), GL_TYPE);
        const GLint location = property(program, GL_UNIFORM, GLuint(i), GL_LOCATION);
        if (type == GL_UNSIGNED_INT_ATOMIC_COUNTER) {
            r.kind = "atomic counter";
        } else if (location >= 0 && (isImageType(type) || isSamplerType(type))) {
            r.kind = isImageType(type) ? "image" : "sampler";
            glGetUniformiv(program, location, &r.binding);  // an opaque uniform's value is its unit
        }
        out.push_back(r);
    }
    return out;
}

}  // namespace

std::set<std::string> declaredResourceNames(const std::vector<ShaderSource>& sources) {
    std::set<std::string> names;
    for (const ShaderSource& source : sources) {
        const std::string text = source.text;
        for (std::size_t start = 0; start < text.size();) {
            std::size_t end = text.find('\n', start);
            if (end == std::string::npos) end = text.size();
            const std::vector<std::string> words = identifiers(text.substr(start, end - start));
            for (const std::string& w : words)
                if (w == "uniform" || w == "buffer") {
                    names.insert(words.begin(), words.end());
                    break;
                }
            start = end + 1;
        }
    }
    return names;
}

std::string checkHostProgram(GLuint program, const std::set<std::string>& moduleNames, const std::string& decodeName,
                             GLenum outputInterface, const char* output) {
    const std::vector<Resource> all = resources(program);
    for (const Resource& r : all) {
        if (moduleNames.count(r.name)) continue;
        std::string why = "the host's " + decodeName + " declares the " + r.kind + " '" + r.name + "'";
        if (r.binding >= 0) {
            why += " at binding " + std::to_string(r.binding);
            for (const Resource& m : all)
                if (moduleNames.count(m.name) && m.kind == r.kind && m.binding == r.binding)
                    why += ", the module's '" + m.name + "'";
        }
        return why +
               ": a decode reads the host's textures only through the module's samplers (slcGbuffer0..3, "
               "slcDepth, slcRsm0..3) and the frame's uniforms, since a resource of its own would alias the "
               "module's bindings or read state nobody sets";
    }
    if (glGetProgramResourceIndex(program, outputInterface, output) == GL_INVALID_INDEX)
        return "the program that includes the host's " + decodeName + " lost its output '" + output +
               "' when it was compiled: the compiler removes what follows a function that never returns, so " +
               decodeName + " does not return for some input (an infinite loop?)";
    return "";
}

}  // namespace slc::detail
