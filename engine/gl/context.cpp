#include "gl/context.h"

#include <glad/gl.h>  // the engine's own loader: glad 2 with glad's names, like any glad-based host

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <dlfcn.h>

#include <cstdio>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace engine {

const char* toString(Backend backend) {
    switch (backend) {
        case Backend::Auto:
            return "auto";
        case Backend::Egl:
            return "egl";
        case Backend::EglSurfaceless:
            return "egl-surfaceless";
        case Backend::EglDevice:
            return "egl-device";
        case Backend::OSMesa:
            return "osmesa";
        case Backend::Glfw:
            return "glfw";
    }
    return "?";
}

bool parse(const std::string& text, Backend& out) {
    for (Backend b :
         {Backend::Auto, Backend::Egl, Backend::EglSurfaceless, Backend::EglDevice, Backend::OSMesa, Backend::Glfw})
        if (text == toString(b)) {
            out = b;
            return true;
        }
    return false;
}

std::unique_ptr<GlContext> GlContext::createSharing() const {
    throw std::runtime_error(std::string("a context sharing objects needs an EGL back end, not ") +
                             toString(backend()));
}

std::string GlContext::renderer() const {
    const GLubyte* text = glGetString(GL_RENDERER);
    return text ? reinterpret_cast<const char*>(text) : "";
}

std::string GlContext::version() const {
    const GLubyte* text = glGetString(GL_VERSION);
    return text ? reinterpret_cast<const char*>(text) : "";
}

static GLADapiproc callLoader(void* userptr, const char* name) {
    return reinterpret_cast<GLADapiproc>((*static_cast<const ProcLoader*>(userptr))(name));
}

void loadGl(ProcLoader loader) {
    const int version = gladLoadGLUserPtr(callLoader, &loader);
    if (version == 0)
        throw std::runtime_error("could not load any GL entry point through the context's get-proc function");
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 5)) {
        const GLubyte* text = glGetString ? glGetString(GL_VERSION) : nullptr;
        throw std::runtime_error("GL 4.5 core is required, the context offers " + std::to_string(major) + "." +
                                 std::to_string(minor) +
                                 (text ? " (\"" + std::string(reinterpret_cast<const char*>(text)) + "\")" : ""));
    }
}

namespace {

[[noreturn]] void fail(Backend backend, const std::string& what) {
    throw std::runtime_error(std::string("GL back end '") + toString(backend) + "': " + what);
}


// libOSMesa is opened when an OSMesa context is first asked for, not linked: a binary then starts on a
// machine that has only its GPU vendor's EGL (scripts/gpu_bench.sh carries slc_bench to one without Mesa's
// 100 MiB of LLVM), and --backend osmesa there names what is missing. The handle stays open until exit:
// contexts and the functions they return live as long as the process.
struct OsMesaLibrary {
    decltype(&::OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&::OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&::OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&::OSMesaGetProcAddress) getProcAddress = nullptr;
    std::string error;  // empty when every function was found
};
const OsMesaLibrary& osmesa() {
    static const OsMesaLibrary library = [] {
        OsMesaLibrary l;
        void* handle = nullptr;
        for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
            if ((handle = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
        if (!handle) {
            const char* why = dlerror();
            l.error = std::string("cannot open libOSMesa.so.8 (Debian: libosmesa6): ") + (why ? why : "not found");
            return l;
        }
        auto find = [&](auto& function, const char* name) {
            function = reinterpret_cast<std::remove_reference_t<decltype(function)>>(dlsym(handle, name));
            if (!function) l.error += std::string(l.error.empty() ? "libOSMesa has no " : ", ") + name;
        };
        find(l.createContextAttribs, "OSMesaCreateContextAttribs");
        find(l.makeCurrent, "OSMesaMakeCurrent");
        find(l.destroyContext, "OSMesaDestroyContext");
        find(l.getProcAddress, "OSMesaGetProcAddress");
        return l;
    }();
    return library;
}

void* eglLoader(const char* name) { return reinterpret_cast<void*>(eglGetProcAddress(name)); }
void* osmesaLoader(const char* name) { return reinterpret_cast<void*>(osmesa().getProcAddress(name)); }
void* glfwLoader(const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); }

void load(Backend backend, ProcLoader loader) {
    try {
        loadGl(loader);
    } catch (const std::exception& e) {
        fail(backend, e.what());
    }
}

std::string eglErrorText() {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "EGL error 0x%04x", unsigned(eglGetError()));
    return buffer;
}

class EglContext final : public GlContext {
public:
    // With `share`, a context sharing that one's objects on the same display, which then stays the first
    // context's to terminate.
    EglContext(Backend backend, EGLDisplay display, EGLContext share = EGL_NO_CONTEXT)
        : mBackend(backend), mDisplay(display), mOwnsDisplay(share == EGL_NO_CONTEXT) {
        EGLint major = 0, minor = 0;
        if (!eglInitialize(mDisplay, &major, &minor)) fail(mBackend, "eglInitialize failed (" + eglErrorText() + ")");
        if (!eglBindAPI(EGL_OPENGL_API)) fail(mBackend, "eglBindAPI(EGL_OPENGL_API) failed (" + eglErrorText() + ")");
        const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
        EGLConfig config = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(mDisplay, configAttribs, &config, 1, &count) || count < 1)
            config = nullptr;  // EGL_KHR_no_config_context: Mesa accepts a context without a config
        const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                         4,
                                         EGL_CONTEXT_MINOR_VERSION,
                                         5,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                         EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                         EGL_CONTEXT_OPENGL_DEBUG,
                                         EGL_TRUE,
                                         EGL_NONE};
        mContext = eglCreateContext(mDisplay, config, share, contextAttribs);
        if (mContext == EGL_NO_CONTEXT)
            fail(mBackend, "no OpenGL 4.5 core context (" + eglErrorText() + "; EGL " + std::to_string(major) + "." +
                               std::to_string(minor) + ", vendor " + safe(eglQueryString(mDisplay, EGL_VENDOR)) + ")");
        makeCurrent();
        load(mBackend, eglLoader);
    }
    ~EglContext() override {
        eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        if (mContext != EGL_NO_CONTEXT) eglDestroyContext(mDisplay, mContext);
        if (mOwnsDisplay) eglTerminate(mDisplay);
    }
    std::unique_ptr<GlContext> createSharing() const override {
        return std::make_unique<EglContext>(mBackend, mDisplay, mContext);
    }
    Backend backend() const override { return mBackend; }
    ProcLoader procAddress() const override { return eglLoader; }
    void makeCurrent() override {
        if (!eglMakeCurrent(mDisplay, EGL_NO_SURFACE, EGL_NO_SURFACE, mContext))
            fail(mBackend, "eglMakeCurrent without a surface failed (" + eglErrorText() + ")");
    }

private:
    static std::string safe(const char* text) { return text ? text : "?"; }
    Backend mBackend;
    EGLDisplay mDisplay;
    bool mOwnsDisplay;
    EGLContext mContext = EGL_NO_CONTEXT;
};

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    const std::string all = std::string(" ") + list + " ";
    return all.find(std::string(" ") + name + " ") != std::string::npos;
}

std::unique_ptr<GlContext> createEglSurfaceless() {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_MESA_platform_surfaceless"))
        fail(Backend::EglSurfaceless, "EGL_MESA_platform_surfaceless is not available");
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!getPlatformDisplay) fail(Backend::EglSurfaceless, "eglGetPlatformDisplayEXT is missing");
    EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY) fail(Backend::EglSurfaceless, "no surfaceless display (" + eglErrorText() + ")");
    return std::make_unique<EglContext>(Backend::EglSurfaceless, display);
}

std::unique_ptr<GlContext> createEglDevice() {
    const char* clientExtensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    if (!hasExtension(clientExtensions, "EGL_EXT_platform_device"))
        fail(Backend::EglDevice, "EGL_EXT_platform_device is not available");
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto getPlatformDisplay =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (!queryDevices || !getPlatformDisplay) fail(Backend::EglDevice, "eglQueryDevicesEXT is missing");
    EGLint count = 0;
    queryDevices(0, nullptr, &count);
    std::vector<EGLDeviceEXT> devices(std::size_t(count > 0 ? count : 0));
    if (count > 0) queryDevices(count, devices.data(), &count);
    std::string errors;
    for (EGLDeviceEXT device : devices) {
        EGLDisplay display = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
        if (display == EGL_NO_DISPLAY) continue;
        try {
            return std::make_unique<EglContext>(Backend::EglDevice, display);
        } catch (const std::exception& e) {
            errors += std::string("; ") + e.what();
        }
    }
    fail(Backend::EglDevice, std::to_string(count) + " EGL device(s), none gave a 4.5 core context" + errors);
}

class OSMesaGlContext final : public GlContext {
public:
    OSMesaGlContext() : mPixels(kSize * kSize * 4) {
        const int attribs[] = {OSMESA_FORMAT,
                               OSMESA_RGBA,
                               OSMESA_DEPTH_BITS,
                               0,
                               OSMESA_PROFILE,
                               OSMESA_CORE_PROFILE,
                               OSMESA_CONTEXT_MAJOR_VERSION,
                               4,
                               OSMESA_CONTEXT_MINOR_VERSION,
                               5,
                               0};
        if (!osmesa().error.empty()) fail(Backend::OSMesa, osmesa().error);
        mContext = osmesa().createContextAttribs(attribs, nullptr);
        if (!mContext) fail(Backend::OSMesa, "OSMesaCreateContextAttribs gave no 4.5 core context");
        makeCurrent();
        load(Backend::OSMesa, osmesaLoader);
    }
    ~OSMesaGlContext() override { osmesa().destroyContext(mContext); }
    Backend backend() const override { return Backend::OSMesa; }
    ProcLoader procAddress() const override { return osmesaLoader; }
    void makeCurrent() override {
        // All rendering goes to framebuffer objects; the default buffer only has to exist.
        if (!osmesa().makeCurrent(mContext, mPixels.data(), GL_UNSIGNED_BYTE, kSize, kSize))
            fail(Backend::OSMesa, "OSMesaMakeCurrent failed");
    }

private:
    static constexpr int kSize = 16;
    OSMesaContext mContext = nullptr;
    std::vector<unsigned char> mPixels;
};

class GlfwContext final : public GlContext {
public:
    explicit GlfwContext(const ContextRequest& request) {
        glfwSetErrorCallback(nullptr);
        if (!glfwInit()) {
            const char* description = nullptr;
            glfwGetError(&description);
            fail(Backend::Glfw, std::string("glfwInit failed: ") + (description ? description : "no display?"));
        }
        glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
        glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
        glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
        glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
        glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
        glfwWindowHint(GLFW_VISIBLE, request.visible ? GLFW_TRUE : GLFW_FALSE);
        mWindow = glfwCreateWindow(request.width > 0 ? request.width : 640, request.height > 0 ? request.height : 360,
                                   request.title ? request.title : "SLC", nullptr, nullptr);
        if (!mWindow) {
            const char* description = nullptr;
            glfwGetError(&description);
            glfwTerminate();
            fail(Backend::Glfw, std::string("no 4.5 core window: ") + (description ? description : "?"));
        }
        makeCurrent();
        load(Backend::Glfw, glfwLoader);
    }
    ~GlfwContext() override {
        glfwDestroyWindow(mWindow);
        glfwTerminate();
    }
    Backend backend() const override { return Backend::Glfw; }
    ProcLoader procAddress() const override { return glfwLoader; }
    void makeCurrent() override { glfwMakeContextCurrent(mWindow); }
    GLFWwindow* window() const override { return mWindow; }
    void swapBuffers() override { glfwSwapBuffers(mWindow); }

private:
    GLFWwindow* mWindow = nullptr;
};

}  // namespace

std::unique_ptr<GlContext> createContext(const ContextRequest& request) {
    switch (request.backend) {
        case Backend::EglSurfaceless:
            return createEglSurfaceless();
        case Backend::EglDevice:
            return createEglDevice();
        case Backend::OSMesa:
            return std::make_unique<OSMesaGlContext>();
        case Backend::Glfw:
            return std::make_unique<GlfwContext>(request);
        case Backend::Egl:
        case Backend::Auto: {
            std::string why;
            try {
                return createEglSurfaceless();
            } catch (const std::exception& e) {
                why = e.what();
            }
            try {
                auto context = createEglDevice();
                context->mNote = "EGL surfaceless failed (" + why + "); using EGL device";
                return context;
            } catch (const std::exception& e) {
                why += std::string("; ") + e.what();
            }
            if (request.backend == Backend::Egl) throw std::runtime_error(why);
            auto context = std::make_unique<OSMesaGlContext>();
            context->mNote = "EGL failed (" + why + "); fell back to OSMesa";
            return context;
        }
    }
    throw std::runtime_error("unknown GL back end");
}

}  // namespace engine
