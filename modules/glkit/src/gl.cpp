#include <glkit/gl.h>

#include <algorithm>
#include <climits>
#include <sstream>
#include <stdexcept>

namespace GLKIT_NAMESPACE::gl {

namespace {
// The scopes alive on this thread (ForgetNamesScope).
thread_local int tForgetting = 0;

void deleteBuffer(GLuint id) {
    if (!ForgetNamesScope::active()) glDeleteBuffers(1, &id);
}
void deleteTexture(GLuint id) {
    if (!ForgetNamesScope::active()) glDeleteTextures(1, &id);
}
void deleteFramebuffer(GLuint id) {
    if (!ForgetNamesScope::active()) glDeleteFramebuffers(1, &id);
}
void deleteVertexArray(GLuint id) {
    if (!ForgetNamesScope::active()) glDeleteVertexArrays(1, &id);
}
void deleteProgram(GLuint id) {
    if (!ForgetNamesScope::active()) glDeleteProgram(id);
}
}  // namespace

ForgetNamesScope::ForgetNamesScope() { ++tForgetting; }
ForgetNamesScope::~ForgetNamesScope() { --tForgetting; }
bool ForgetNamesScope::active() { return tForgetting > 0; }

void label(GLenum identifier, GLuint id, const std::string& text) {
    if (glObjectLabel && !text.empty()) glObjectLabel(identifier, id, -1, text.c_str());
}

Buffer::Buffer(const std::string& labelText, std::size_t bytes, const void* data, GLbitfield flags) : mBytes(bytes) {
    GLuint id = 0;
    glCreateBuffers(1, &id);
    mName = Name(id, deleteBuffer);
    // Zero-sized storage is not allowed; keep one word so that binding an empty buffer stays valid.
    glNamedBufferStorage(id, bytes > 0 ? GLsizeiptr(bytes) : 4, data, flags);
    label(GL_BUFFER, id, labelText);
}

void Buffer::upload(const void* data, std::size_t bytes, std::size_t offset) {
    glNamedBufferSubData(id(), GLintptr(offset), GLsizeiptr(bytes), data);
}

void Buffer::clearToZero() {
    const GLuint zero = 0;
    glClearNamedBufferData(id(), GL_R32UI, GL_RED_INTEGER, GL_UNSIGNED_INT, &zero);
}

std::vector<unsigned char> Buffer::download() const {
    std::vector<unsigned char> out(mBytes);
    if (mBytes > 0) glGetNamedBufferSubData(id(), 0, GLsizeiptr(mBytes), out.data());
    return out;
}

Texture::Texture(const std::string& labelText, GLenum internalFormat, int width, int height, int layers, int levels)
    : mWidth(width), mHeight(height), mFormat(internalFormat) {
    GLuint id = 0;
    glCreateTextures(layers > 0 ? GL_TEXTURE_2D_ARRAY : GL_TEXTURE_2D, 1, &id);
    mName = Name(id, deleteTexture);
    if (layers > 0) glTextureStorage3D(id, levels, internalFormat, width, height, layers);
    else
        glTextureStorage2D(id, levels, internalFormat, width, height);
    setFilter(GL_NEAREST, GL_NEAREST);
    setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    label(GL_TEXTURE, id, labelText);
}

BufferTexture::BufferTexture(const std::string& labelText, GLenum internalFormat, const Buffer& buffer) {
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_BUFFER, 1, &id);
    mName = Name(id, deleteTexture);
    glTextureBuffer(id, internalFormat, buffer.id());
    label(GL_TEXTURE, id, labelText);
}

void Texture::setFilter(GLenum minFilter, GLenum magFilter) {
    glTextureParameteri(id(), GL_TEXTURE_MIN_FILTER, GLint(minFilter));
    glTextureParameteri(id(), GL_TEXTURE_MAG_FILTER, GLint(magFilter));
}

void Texture::setWrap(GLenum s, GLenum t) {
    glTextureParameteri(id(), GL_TEXTURE_WRAP_S, GLint(s));
    glTextureParameteri(id(), GL_TEXTURE_WRAP_T, GLint(t));
}

Framebuffer::Framebuffer(const std::string& labelText, const std::vector<GLuint>& colors, GLuint depth) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    mName = Name(id, deleteFramebuffer);
    std::vector<GLenum> drawBuffers;
    for (std::size_t i = 0; i < colors.size(); ++i) {
        glNamedFramebufferTexture(id, GLenum(GL_COLOR_ATTACHMENT0 + i), colors[i], 0);
        drawBuffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    }
    if (depth != 0) glNamedFramebufferTexture(id, GL_DEPTH_ATTACHMENT, depth, 0);
    if (drawBuffers.empty()) glNamedFramebufferDrawBuffer(id, GL_NONE);
    else
        glNamedFramebufferDrawBuffers(id, GLsizei(drawBuffers.size()), drawBuffers.data());
    const GLenum status = glCheckNamedFramebufferStatus(id, GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        std::ostringstream message;
        message << "framebuffer '" << labelText << "' is incomplete (status 0x" << std::hex << status << ")";
        throw std::runtime_error(message.str());
    }
    label(GL_FRAMEBUFFER, id, labelText);
}

Framebuffer::Framebuffer(const std::string& labelText) {
    GLuint id = 0;
    glCreateFramebuffers(1, &id);
    mName = Name(id, deleteFramebuffer);
    label(GL_FRAMEBUFFER, id, labelText);
}

VertexArray::VertexArray(const std::string& labelText) {
    GLuint id = 0;
    glCreateVertexArrays(1, &id);
    mName = Name(id, deleteVertexArray);
    label(GL_VERTEX_ARRAY, id, labelText);
}

Program::Program(GLuint id, const std::string& labelText) : mName(id, deleteProgram), mLabel(labelText) {
    gl::label(GL_PROGRAM, id, labelText);
    GLint count = 0, longest = 0;
    glGetProgramiv(id, GL_ACTIVE_UNIFORMS, &count);
    glGetProgramiv(id, GL_ACTIVE_UNIFORM_MAX_LENGTH, &longest);
    std::string name(std::size_t(std::max(longest, 1)), '\0');
    for (GLint i = 0; i < count; ++i) {
        GLsizei length = 0;
        glGetActiveUniformName(id, GLuint(i), GLsizei(name.size()), &length, name.data());
        const std::string uniformName(name.data(), std::size_t(length));
        const GLint location = glGetUniformLocation(id, uniformName.c_str());
        if (location < 0) continue;  // members of uniform blocks have no location
        mUniforms.emplace_back(uniformName, location);
        // An array is listed as "name[0]"; glGetUniformLocation also answers to the bare name.
        const std::string suffix = "[0]";
        if (uniformName.size() > suffix.size() &&
            uniformName.compare(uniformName.size() - suffix.size(), suffix.size(), suffix) == 0)
            mUniforms.emplace_back(uniformName.substr(0, uniformName.size() - suffix.size()), location);
    }
}

GLint Program::uniform(const char* name) const {
    for (const auto& [uniformName, location] : mUniforms)
        if (uniformName == name) return location;
    return -1;
}

GLint Program::requireUniform(const char* name) const {
    const GLint location = uniform(name);
    if (location < 0)
        throw std::logic_error("program '" + mLabel + "' has no active uniform '" + name +
                               "' (misspelt, or unused in this permutation and dropped by the compiler)");
    return location;
}

template <> void Uniform<GLint>::set(const GLint* values, GLsizei count) const {
    glProgramUniform1iv(mProgram, mLocation, count, values);
}
template <> void Uniform<GLuint>::set(const GLuint* values, GLsizei count) const {
    glProgramUniform1uiv(mProgram, mLocation, count, values);
}
template <> void Uniform<float>::set(const float* values, GLsizei count) const {
    glProgramUniform1fv(mProgram, mLocation, count, values);
}
template <> void Uniform<bool>::set(const bool* values, GLsizei count) const {
    for (GLsizei i = 0; i < count; ++i) glProgramUniform1i(mProgram, mLocation + i, values[i] ? 1 : 0);
}
template <> void Uniform<glm::ivec2>::set(const glm::ivec2* values, GLsizei count) const {
    glProgramUniform2iv(mProgram, mLocation, count, &values[0].x);
}
template <> void Uniform<glm::ivec4>::set(const glm::ivec4* values, GLsizei count) const {
    glProgramUniform4iv(mProgram, mLocation, count, &values[0].x);
}
template <> void Uniform<glm::vec2>::set(const glm::vec2* values, GLsizei count) const {
    glProgramUniform2fv(mProgram, mLocation, count, &values[0].x);
}
template <> void Uniform<glm::vec3>::set(const glm::vec3* values, GLsizei count) const {
    glProgramUniform3fv(mProgram, mLocation, count, &values[0].x);
}
template <> void Uniform<glm::vec4>::set(const glm::vec4* values, GLsizei count) const {
    glProgramUniform4fv(mProgram, mLocation, count, &values[0].x);
}
template <> void Uniform<glm::mat4>::set(const glm::mat4* values, GLsizei count) const {
    glProgramUniformMatrix4fv(mProgram, mLocation, count, GL_FALSE, &values[0][0][0]);
}

DebugOutput::DebugOutput(Sink sink) : mSink(std::move(sink)) {
    glEnable(GL_DEBUG_OUTPUT);
    glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
    glDebugMessageCallback(&DebugOutput::callback, this);
    // Notifications (buffer placement hints and the like) are noise; keep the rest.
    glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DEBUG_SEVERITY_NOTIFICATION, 0, nullptr, GL_FALSE);
}

DebugOutput::~DebugOutput() { glDebugMessageCallback(nullptr, nullptr); }

void GLAPIENTRY DebugOutput::callback(GLenum, GLenum type, GLuint, GLenum severity, GLsizei length,
                                      const GLchar* message, const void* user) {
    auto* self = static_cast<DebugOutput*>(const_cast<void*>(user));
    const std::string text(message, length >= 0 ? std::size_t(length) : std::strlen(message));
    if (type == GL_DEBUG_TYPE_ERROR) {
        ++self->mErrors;
        self->mErrorMessages.push_back(text);
    }
    if (self->mSink) self->mSink(type, severity, text);
}

void checkStorageBlock(std::size_t bytes, const std::string& what, const std::string& remedy) {
    const std::size_t limit = maxStorageBlockBytes();
    if (bytes <= limit) return;
    throw std::runtime_error(what + " would need " + mebibytesText(bytes) +
                             ", more than the driver's largest storage block (" + mebibytesText(limit) + "); " +
                             remedy);
}

std::string mebibytesText(std::size_t bytes) {
    return std::to_string((bytes + (std::size_t(1) << 20) - 1) >> 20) + " MiB";
}

std::size_t maxStorageBlockBytes() {
    GLint64 bytes = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &bytes);
    return std::size_t(bytes);
}

std::size_t maxTextureBufferTexels() {
    GLint64 texels = 0;
    glGetInteger64v(GL_MAX_TEXTURE_BUFFER_SIZE, &texels);
    return std::size_t(std::clamp<GLint64>(texels, 0, INT_MAX));
}

}  // namespace GLKIT_NAMESPACE::gl
