#include "input_checks.h"

#include <glkit/gl.h>

#include <initializer_list>
#include <sstream>

namespace slc::detail {

namespace {

struct Level {
    GLint width = 0, height = 0, format = 0;
};
Level levelOf(GLuint texture, GLint level) {
    Level l;
    glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_WIDTH, &l.width);
    glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_HEIGHT, &l.height);
    glGetTextureLevelParameteriv(texture, level, GL_TEXTURE_INTERNAL_FORMAT, &l.format);
    return l;
}

const char* formatName(GLint format) {
    switch (format) {
        case GL_RGBA32F:
            return "RGBA32F";
        case GL_RGBA16F:
            return "RGBA16F";
        case GL_RGBA8:
            return "RGBA8";
        case GL_RGB32F:
            return "RGB32F";
        case GL_R32F:
            return "R32F";
        case GL_DEPTH_COMPONENT32F:
            return "DEPTH_COMPONENT32F";
        case GL_DEPTH_COMPONENT24:
            return "DEPTH_COMPONENT24";
    }
    return nullptr;
}
std::string describe(GLint format) {
    std::ostringstream out;
    if (const char* name = formatName(format)) out << name;
    else
        out << "format 0x" << std::hex << format;
    return out.str();
}
std::string sizeText(GLint w, GLint h) { return std::to_string(w) + "x" + std::to_string(h); }

bool isMipmapFilter(GLint filter) {
    return filter == GL_NEAREST_MIPMAP_NEAREST || filter == GL_LINEAR_MIPMAP_NEAREST ||
           filter == GL_NEAREST_MIPMAP_LINEAR || filter == GL_LINEAR_MIPMAP_LINEAR;
}

// GL_TEXTURE_2D and the others by name (issue 40: not as hex); other values in hex.
std::string textureTargetName(GLint target) {
    switch (target) {
        case GL_TEXTURE_1D:
            return "GL_TEXTURE_1D";
        case GL_TEXTURE_2D:
            return "GL_TEXTURE_2D";
        case GL_TEXTURE_3D:
            return "GL_TEXTURE_3D";
        case GL_TEXTURE_1D_ARRAY:
            return "GL_TEXTURE_1D_ARRAY";
        case GL_TEXTURE_2D_ARRAY:
            return "GL_TEXTURE_2D_ARRAY";
        case GL_TEXTURE_RECTANGLE:
            return "GL_TEXTURE_RECTANGLE";
        case GL_TEXTURE_CUBE_MAP:
            return "GL_TEXTURE_CUBE_MAP";
        case GL_TEXTURE_CUBE_MAP_ARRAY:
            return "GL_TEXTURE_CUBE_MAP_ARRAY";
        case GL_TEXTURE_BUFFER:
            return "GL_TEXTURE_BUFFER";
        case GL_TEXTURE_2D_MULTISAMPLE:
            return "GL_TEXTURE_2D_MULTISAMPLE";
        case GL_TEXTURE_2D_MULTISAMPLE_ARRAY:
            return "GL_TEXTURE_2D_MULTISAMPLE_ARRAY";
    }
    std::ostringstream out;
    out << "0x" << std::hex << target;
    return out.str();
}

std::string notTexture(GLuint name, const std::string& field) {
    if (glIsTexture(name)) return {};
    return field + " (GL name " + std::to_string(name) + ") is not a texture";
}

// The module reads its inputs through sampler2D and writes its outputs through image2D: any other target
// (an array, a cube map, a 3D texture) would read or write nothing, silently.
std::string not2D(GlName name, const std::string& field) {
    GLint target = 0;
    glGetTextureParameteriv(name, GL_TEXTURE_TARGET, &target);
    if (target == GL_TEXTURE_2D) return {};
    std::ostringstream why;
    why << field << " (GL name " << name << ") is not a GL_TEXTURE_2D (its target is " << textureTargetName(target)
        << "); the module reads and writes 2D textures only";
    return why.str();
}

// An input that is also one of the frame's outputs: the pass that writes it would read it.
std::string isAnOutput(GlName name, const std::string& field, const FrameOutputs& out) {
    for (const OutputChannel& c : outputChannels())
        if (out.has(c.output) && out[c.output] == name)
            return field + " is " + c.field + " (GL name " + std::to_string(name) +
                   "): a texture the frame writes cannot be one it reads";
    return {};
}

// An output the module writes through an image unit: RGBA32F, complete, at least the frame's size.
std::string checkOutput(const FrameInputs& in, GlName out, const OutputChannel& channel) {
    const std::string field = channel.field;
    const char* what = channel.quantity;
    if (std::string why = notTexture(out, field); !why.empty()) return why;
    if (std::string why = not2D(out, field); !why.empty()) return why;
    const Level o = levelOf(out, 0);
    if (GLenum(o.format) != channel.format)
        return field + " is " + describe(o.format) + "; " + what + " is written as " + describe(GLint(channel.format));
    if (o.width < in.size.x || o.height < in.size.y)
        return field + " is " + sizeText(o.width, o.height) + ", smaller than FrameInputs::size " +
               sizeText(in.size.x, in.size.y);
    GLint immutable = 0, minFilter = 0, baseLevel = 0, maxLevel = 0;
    glGetTextureParameteriv(out, GL_TEXTURE_IMMUTABLE_FORMAT, &immutable);
    glGetTextureParameteriv(out, GL_TEXTURE_MIN_FILTER, &minFilter);
    glGetTextureParameteriv(out, GL_TEXTURE_BASE_LEVEL, &baseLevel);
    glGetTextureParameteriv(out, GL_TEXTURE_MAX_LEVEL, &maxLevel);
    if (!immutable && isMipmapFilter(minFilter) && maxLevel > baseLevel && levelOf(out, baseLevel + 1).width == 0)
        return field +
               " is incomplete: its min filter uses mipmaps but it has one level (set "
               "GL_TEXTURE_MIN_FILTER to GL_NEAREST or GL_LINEAR, or allocate it with glTextureStorage2D)";
    return {};
}

}  // namespace

std::string checkTextures(const FrameInputs& in, const FrameOutputs& out, bool standardRsm) {
    const std::string frameSize = sizeText(in.size.x, in.size.y);
    const auto& channels = outputChannels();
    for (std::size_t i = 0; i < channels.size(); ++i) {
        const OutputChannel& c = channels[i];
        if (!out.has(c.output)) continue;
        if (std::string why = checkOutput(in, out[c.output], c); !why.empty()) return why;
        for (std::size_t j = 0; j < i; ++j)
            if (out[c.output] == out[channels[j].output])
                return std::string(c.field) + " is " + channels[j].field + " (GL name " +
                       std::to_string(out[c.output]) + "); " + c.quantity + " needs a texture of its own";
    }
    for (int i = 0; i < kSurfaceSlots; ++i) {
        const GLuint name = i < 4 ? in.gbuffer[i] : in.depth;
        if (name == 0) continue;
        const std::string field = surfaceField(i);
        if (std::string why = notTexture(name, field); !why.empty()) return why;
        if (std::string why = not2D(name, field); !why.empty()) return why;
        if (std::string why = isAnOutput(name, field, out); !why.empty()) return why;
        const Level g = levelOf(name, 0);
        if (g.width < in.size.x || g.height < in.size.y)
            return field + " is " + sizeText(g.width, g.height) + ", smaller than FrameInputs::size " + frameSize;
    }
    // The standard RSM layout of slc.h: position and flux need 32-bit floats, normal and base colour 16 at
    // least. The host's own layout (rsmDecodeGlsl) is the host's: only its names are checked.
    for (int i = 0; i < 4; ++i) {
        const std::string field = "FrameInputs::rsm[" + std::to_string(i) + "]";
        if (!standardRsm) {
            if (in.rsm[i] == 0) continue;
            if (std::string why = notTexture(in.rsm[i], field); !why.empty()) return why;
            if (std::string why = not2D(in.rsm[i], field); !why.empty()) return why;
            if (std::string why = isAnOutput(in.rsm[i], field, out); !why.empty()) return why;
            continue;
        }
        if (in.rsm[i] == 0) return field + " is 0: the standard RSM layout needs all four textures";
        if (std::string why = notTexture(in.rsm[i], field); !why.empty()) return why;
        if (std::string why = not2D(in.rsm[i], field); !why.empty()) return why;
        if (std::string why = isAnOutput(in.rsm[i], field, out); !why.empty()) return why;
        const Level r = levelOf(in.rsm[i], 0);
        if (r.width != in.rsmSize.x || r.height != in.rsmSize.y)
            return field + " is " + sizeText(r.width, r.height) + ", not FrameInputs::rsmSize " +
                   sizeText(in.rsmSize.x, in.rsmSize.y);
        const bool wide = i == 0 || i == 2;
        if (r.format != GL_RGBA32F && (wide || r.format != GL_RGBA16F))
            return field + " is " + describe(r.format) + "; it must be " + (wide ? "RGBA32F" : "RGBA16F or RGBA32F");
    }
    return {};
}

std::string checkOcclusionInputs(const OcclusionInputs& occlusion, bool readsData, bool readsTextures,
                                 const std::string& hookName) {
    const struct {
        GlName name;
        bool read;
        const char *field, *sampler, *targetName;
        GLint target;
    } inputs[] = {
        {occlusion.data, readsData, "FrameInputs::occlusion.data", "slcOcclusionData", "GL_TEXTURE_BUFFER",
         GL_TEXTURE_BUFFER},
        {occlusion.textures, readsTextures, "FrameInputs::occlusion.textures", "slcOcclusionTextures",
         "GL_TEXTURE_2D_ARRAY", GL_TEXTURE_2D_ARRAY},
    };
    for (const auto& input : inputs) {
        if (input.name == 0) {
            if (input.read)
                return std::string(input.field) + " is 0, but the host's " + hookName + " reads " + input.sampler +
                       ": pass the texture it reads";
            continue;
        }
        if (std::string why = notTexture(input.name, input.field); !why.empty()) return why;
        // A buffer texture has no texture parameters (querying its target is an error): it is told by its
        // data store, which every other texture lacks.
        GLint store = 0, target = GL_TEXTURE_BUFFER;
        glGetTextureLevelParameteriv(input.name, 0, GL_TEXTURE_BUFFER_DATA_STORE_BINDING, &store);
        if (store == 0) glGetTextureParameteriv(input.name, GL_TEXTURE_TARGET, &target);
        if (target != input.target || (target == GL_TEXTURE_BUFFER && store == 0)) {
            std::ostringstream why;
            why << input.field << " (GL name " << input.name << ") is not a " << input.targetName;
            if (target != GL_TEXTURE_BUFFER) why << " (its target is " << textureTargetName(target) << ")";
            else if (store == 0)
                why << " with a buffer attached";
            why << "; " << input.sampler << " reads one";
            return why.str();
        }
    }
    return {};
}

std::string surfaceField(int slot) {
    return slot < 4 ? "FrameInputs::gbuffer[" + std::to_string(slot) + "]" : std::string("FrameInputs::depth");
}
std::string surfaceSampler(int slot) {
    return slot < 4 ? "slcGbuffer" + std::to_string(slot) : std::string("slcDepth");
}

}  // namespace slc::detail
