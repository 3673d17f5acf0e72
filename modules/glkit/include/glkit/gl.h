// glkit: RAII wrappers of GL names, programs with cached uniform locations, typed uniforms, labels, debug
// groups and debug output (with shader.h: the GLSL include library; timer.h: the pass timer).
//
// glkit binds to no loader of its own. Each user compiles its own copy (glkit_add_sources in glkit.cmake)
// against its own loader's header (GLKIT_LOADER_HEADER) into its own namespace (GLKIT_NAMESPACE): the SLC
// module's copy is slc::gl over its prefixed glad, the engine's is engine::gl over a glad of its own. Two
// copies in one program therefore never share a symbol or a loader. Each user also defines
// loadEntryPoints() and entryPointsLoaded() for its loader.
//
// Every object is created with a label (glObjectLabel), so RenderDoc and KHR_debug messages name it.
// Every wrapper owns its name and deletes it; names the host owns (its textures) are passed as plain
// GLuint and never wrapped. All calls must come from the thread whose GL context is current.
#pragma once

#if !defined(GLKIT_NAMESPACE) || !defined(GLKIT_LOADER_HEADER)
#error "glkit is compiled per user: define GLKIT_NAMESPACE and GLKIT_LOADER_HEADER (glkit_add_sources sets both)"
#endif
#include GLKIT_LOADER_HEADER

#include <glm/glm.hpp>

#include <cstddef>
#include <cstring>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace GLKIT_NAMESPACE::gl {

// A context's get-proc function (eglGetProcAddress, OSMesaGetProcAddress, glfwGetProcAddress, cast).
using ProcLoader = void* (*)(const char* name);

// Defined by the user of this copy, for its loader: loads the GL 4.5 entry points through `loader`, or
// throws std::runtime_error naming what the context offers when it is not GL 4.5 core. The entry points are
// process-wide: every context of one driver shares them.
void loadEntryPoints(ProcLoader loader);
bool entryPointsLoaded();

// A move-only GL name with a deleter.
class Name {
public:
    using Deleter = void (*)(GLuint);
    Name() = default;
    Name(GLuint id, Deleter deleter) : mId(id), mDeleter(deleter) {}
    Name(Name&& other) noexcept : mId(std::exchange(other.mId, 0)), mDeleter(other.mDeleter) {}
    Name& operator=(Name&& other) noexcept {
        if (this != &other) {
            reset();
            mId = std::exchange(other.mId, 0);
            mDeleter = other.mDeleter;
        }
        return *this;
    }
    Name(const Name&) = delete;
    Name& operator=(const Name&) = delete;
    ~Name() { reset(); }
    GLuint id() const { return mId; }
    explicit operator bool() const { return mId != 0; }
    void reset() {
        if (mId != 0 && mDeleter) mDeleter(mId);
        mId = 0;
    }

private:
    GLuint mId = 0;
    Deleter mDeleter = nullptr;
};

// While one is alive on this thread, glkit's objects forget their GL names instead of deleting them when
// they are destroyed: for objects whose GL context is already gone (its names went with it, and a call now
// has no context to act on). Per thread, as a current context is.
class ForgetNamesScope {
public:
    ForgetNamesScope();
    ~ForgetNamesScope();
    ForgetNamesScope(const ForgetNamesScope&) = delete;
    ForgetNamesScope& operator=(const ForgetNamesScope&) = delete;
    static bool active();
};

void label(GLenum identifier, GLuint id, const std::string& text);

class Buffer {
public:
    Buffer() = default;
    // Immutable storage (glNamedBufferStorage) of `bytes` bytes; `data` may be null.
    Buffer(const std::string& label, std::size_t bytes, const void* data = nullptr,
           GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
    GLuint id() const { return mName.id(); }
    std::size_t size() const { return mBytes; }
    void upload(const void* data, std::size_t bytes, std::size_t offset = 0);
    void clearToZero();
    std::vector<unsigned char> download() const;
    template <class T> std::vector<T> downloadAs() const {
        std::vector<unsigned char> bytes = download();
        std::vector<T> out(bytes.size() / sizeof(T));
        if (!out.empty()) std::memcpy(out.data(), bytes.data(), out.size() * sizeof(T));
        return out;
    }

private:
    Name mName;
    std::size_t mBytes = 0;
};

class Texture {
public:
    Texture() = default;
    // 2D texture (layers == 0) or 2D array, `levels` mip levels, immutable storage.
    Texture(const std::string& label, GLenum internalFormat, int width, int height, int layers = 0, int levels = 1);
    GLuint id() const { return mName.id(); }
    int width() const { return mWidth; }
    int height() const { return mHeight; }
    GLenum format() const { return mFormat; }
    void setFilter(GLenum minFilter, GLenum magFilter);
    void setWrap(GLenum s, GLenum t);

private:
    Name mName;
    int mWidth = 0, mHeight = 0;
    GLenum mFormat = 0;
};

// A buffer texture (GL_TEXTURE_BUFFER): `buffer`'s whole store read as texels of `internalFormat` through
// texelFetch on a *samplerBuffer. It views the buffer and does not own it: the buffer must outlive it, and
// a buffer reallocated needs a new BufferTexture.
class BufferTexture {
public:
    BufferTexture() = default;
    BufferTexture(const std::string& label, GLenum internalFormat, const Buffer& buffer);
    GLuint id() const { return mName.id(); }
    explicit operator bool() const { return bool(mName); }

private:
    Name mName;
};

class Framebuffer {
public:
    Framebuffer() = default;
    // Attaches `colors` (GL names, level 0) to GL_COLOR_ATTACHMENT0.. and `depth` (0 for none); throws if
    // the framebuffer is incomplete.
    Framebuffer(const std::string& label, const std::vector<GLuint>& colors, GLuint depth);
    // A framebuffer whose attachments (or default size, for attachment-less rendering) the caller sets.
    explicit Framebuffer(const std::string& label);
    GLuint id() const { return mName.id(); }
    explicit operator bool() const { return bool(mName); }

private:
    Name mName;
};

class VertexArray {
public:
    VertexArray() = default;
    explicit VertexArray(const std::string& label);
    GLuint id() const { return mName.id(); }

private:
    Name mName;
};

// A linked program with the locations of its active uniforms, read once at link time.
class Program {
public:
    Program() = default;
    Program(GLuint id, const std::string& label);
    GLuint id() const { return mName.id(); }
    // The cached location of an active uniform, -1 when there is none (the compiler may drop unused ones).
    GLint uniform(const char* name) const;
    // The same, but a missing uniform throws std::logic_error naming the program and the uniform.
    GLint requireUniform(const char* name) const;

private:
    Name mName;
    std::string mLabel;
    std::vector<std::pair<std::string, GLint>> mUniforms;
};

// A typed uniform of one program: its location is resolved when the wrapper is made (normally right after
// the program links) and a uniform the program lacks is an error then, not a silent -1 at every set().
// set() writes through glProgramUniform*, so the program need not be bound.
// An array uniform (T name[N]) takes set(values, count). A uniform that only some permutations of a program
// keep (and the compiler drops from the others) is made with Uniform::inPermutation: set() is then a no-op
// where the program lacks it, as GL ignores location −1.
template <class T> class Uniform {
public:
    Uniform(const Program& program, const char* name)
        : mProgram(program.id()), mLocation(program.requireUniform(name)) {}
    static Uniform inPermutation(const Program& program, const char* name) {
        return Uniform(program.id(), program.uniform(name));
    }
    void set(const T& value) const { set(&value, 1); }
    void set(const T* values, GLsizei count) const;

private:
    Uniform(GLuint program, GLint location) : mProgram(program), mLocation(location) {}
    GLuint mProgram;
    GLint mLocation;
};
template <> void Uniform<GLint>::set(const GLint* values, GLsizei count) const;
template <> void Uniform<GLuint>::set(const GLuint* values, GLsizei count) const;
template <> void Uniform<bool>::set(const bool* values, GLsizei count) const;
template <> void Uniform<float>::set(const float* values, GLsizei count) const;
template <> void Uniform<glm::ivec2>::set(const glm::ivec2* values, GLsizei count) const;
template <> void Uniform<glm::ivec4>::set(const glm::ivec4* values, GLsizei count) const;
template <> void Uniform<glm::vec2>::set(const glm::vec2* values, GLsizei count) const;
template <> void Uniform<glm::vec3>::set(const glm::vec3* values, GLsizei count) const;
template <> void Uniform<glm::vec4>::set(const glm::vec4* values, GLsizei count) const;
template <> void Uniform<glm::mat4>::set(const glm::mat4* values, GLsizei count) const;

// glPushDebugGroup for the lifetime of the scope, so captures show one group per pass.
class DebugGroup {
public:
    explicit DebugGroup(const char* name) { glPushDebugGroup(GL_DEBUG_SOURCE_APPLICATION, 0, -1, name); }
    ~DebugGroup() { glPopDebugGroup(); }
    DebugGroup(const DebugGroup&) = delete;
    DebugGroup& operator=(const DebugGroup&) = delete;
};

// KHR_debug output with a message sink. Errors are counted so a test can fail on any GL error.
class DebugOutput {
public:
    using Sink = std::function<void(GLenum type, GLenum severity, const std::string& message)>;
    // Installs the callback on the current context (synchronous output, so a failing call is on the stack).
    explicit DebugOutput(Sink sink = {});
    ~DebugOutput();
    DebugOutput(const DebugOutput&) = delete;
    DebugOutput& operator=(const DebugOutput&) = delete;
    int errorCount() const { return mErrors; }
    const std::vector<std::string>& errors() const { return mErrorMessages; }

private:
    static void GLAPIENTRY callback(GLenum source, GLenum type, GLuint id, GLenum severity, GLsizei length,
                                    const GLchar* message, const void* user);
    Sink mSink;
    int mErrors = 0;
    std::vector<std::string> mErrorMessages;
};

// Largest buffer the driver allows for shader storage (GL_MAX_SHADER_STORAGE_BLOCK_SIZE).
std::size_t maxStorageBlockBytes();
// Throws std::runtime_error when a storage buffer of `bytes` would exceed that limit, naming `what` (the
// buffer and how its size arises), both sizes and `remedy`. Every module storage buffer is checked here.
void checkStorageBlock(std::size_t bytes, const std::string& what, const std::string& remedy);
// Most texels a buffer texture may have (GL_MAX_TEXTURE_BUFFER_SIZE), at most INT_MAX: texelFetch takes an
// int.
std::size_t maxTextureBufferTexels();
// "N MiB", rounded up: how the storage-block errors state sizes.
std::string mebibytesText(std::size_t bytes);

}  // namespace GLKIT_NAMESPACE::gl
