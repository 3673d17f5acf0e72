#include <slc/rsm.h>

#include "technique.h"  // moduleShaderSources

#include <glkit/gl.h>

#include <stdexcept>
#include <string>

namespace slc {

struct Rsm::Impl {
    glm::ivec2 size{0};
    gl::Texture targets[4], depth;
    gl::Framebuffer framebuffer;
    bool released = false;
};

const Rsm::Impl& Rsm::live(const char* member) const {
    if (mImpl->released)
        throw std::logic_error(std::string("slc::Rsm::") + member + " after release(): it has forgotten its GL names");
    return *mImpl;
}

Rsm::Rsm(ProcLoader getProcAddress, glm::ivec2 size, const char* label) : mImpl(std::make_unique<Impl>()) {
    gl::loadEntryPoints(getProcAddress);
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (size.x <= 0 || size.y <= 0 || size.x > maxSize || size.y > maxSize)
        throw std::runtime_error("slc::Rsm: size " + std::to_string(size.x) + "x" + std::to_string(size.y) +
                                 " must be positive and at most GL_MAX_TEXTURE_SIZE (" + std::to_string(maxSize) + ")");
    const std::string prefix = std::string(label ? label : "slc") + "/rsm ";
    const struct {
        const char* name;
        GLenum format;
    } layout[4] = {{"position", GL_RGBA32F},
                   {"normal+roughness", GL_RGBA16F},
                   {"flux+metallic", GL_RGBA32F},
                   {"base+specular", GL_RGBA16F}};
    Impl& m = *mImpl;
    m.size = size;
    for (int i = 0; i < 4; ++i) m.targets[i] = gl::Texture(prefix + layout[i].name, layout[i].format, size.x, size.y);
    m.depth = gl::Texture(prefix + "depth", GL_DEPTH_COMPONENT32F, size.x, size.y);
    m.framebuffer =
        gl::Framebuffer(prefix + "framebuffer",
                        {m.targets[0].id(), m.targets[1].id(), m.targets[2].id(), m.targets[3].id()}, m.depth.id());
}

Rsm::~Rsm() {
    if (!mImpl->released) return;
    const gl::ForgetNamesScope forget;  // its members forget their names as they go
    mImpl.reset();
}

void Rsm::release() { mImpl->released = true; }

glm::ivec2 Rsm::size() const { return live("size").size; }
GlName Rsm::framebuffer() const { return live("framebuffer").framebuffer.id(); }
GlName Rsm::depth() const { return live("depth").depth.id(); }

GlName Rsm::texture(int index) const {
    if (index < 0 || index > 3)
        throw std::out_of_range("slc::Rsm::texture: index " + std::to_string(index) + " not in 0..3");
    return live("texture").targets[index].id();
}

void Rsm::clear() {
    const float zero[4] = {0.0f, 0.0f, 0.0f, 0.0f};
    for (int i = 0; i < 4; ++i) glClearNamedFramebufferfv(framebuffer(), GL_COLOR, i, zero);
    glClearNamedFramebufferfi(framebuffer(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
}

void Rsm::fill(FrameInputs& inputs) const {
    for (int i = 0; i < 4; ++i) inputs.rsm[i] = texture(i);
    inputs.rsmSize = size();
}

float rsmTexelArea(const glm::mat4& proj, glm::ivec2 size) {
    return 4.0f / (proj[0][0] * proj[1][1] * float(size.x) * float(size.y));
}

const char* rsmWriteGlsl() {
    static const std::string text = [] {
        for (const ShaderSource& source : moduleShaderSources())
            if (std::string(source.path) == "slc/slc_rsm_write.glsl") return std::string(source.text);
        throw std::logic_error("slc::rsmWriteGlsl: slc/slc_rsm_write.glsl is not embedded");
    }();
    return text.c_str();
}

}  // namespace slc
