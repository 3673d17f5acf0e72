// GL contexts behind one interface: EGL surfaceless, EGL device, OSMesa (headless) and a GLFW window.
// Each asks for a 4.5 core context with debug output and loads the engine's GL loader (glad 2, glad's own
// names) through its get-proc function. GL-free: a user loads its own loader through procAddress(), as the
// module's tests load the module's.
#pragma once

#include <memory>
#include <string>

struct GLFWwindow;

namespace engine {

enum class Backend {
    Auto,            // EGL (surfaceless, then device), falling back to OSMesa with a note
    Egl,             // EGL surfaceless, then EGL device
    EglSurfaceless,  // EGL_MESA_platform_surfaceless
    EglDevice,       // EGL_EXT_platform_device
    OSMesa,
    Glfw,  // an X11 window (Xvfb in tests)
};
const char* toString(Backend backend);
bool parse(const std::string& text, Backend& out);

struct ContextRequest {
    Backend backend = Backend::Auto;
    int width = 0, height = 0;  // window size (GLFW); 0 = 640 × 360
    bool visible = false;       // GLFW: show the window
    const char* title = nullptr;
};

// A context's get-proc function (the same type as slc::ProcLoader).
using ProcLoader = void* (*)(const char* name);

// Loads the engine's loader through `loader`; throws std::runtime_error unless the context is GL 4.5 core.
void loadGl(ProcLoader loader);

class GlContext {
public:
    virtual ~GlContext() = default;
    virtual Backend backend() const = 0;
    virtual void makeCurrent() = 0;
    virtual ProcLoader procAddress() const = 0;
    virtual GLFWwindow* window() const { return nullptr; }
    virtual void swapBuffers() {}
    // A second context that shares this one's objects (buffers, textures, programs; not containers such as
    // vertex arrays and framebuffers), current when it returns, to be destroyed before this one. EGL back
    // ends only; the others throw std::runtime_error.
    virtual std::unique_ptr<GlContext> createSharing() const;
    std::string renderer() const;
    std::string version() const;
    // Set when Backend::Auto fell back (why EGL was not used).
    const std::string& note() const { return mNote; }

protected:
    friend std::unique_ptr<GlContext> createContext(const ContextRequest&);
    std::string mNote;
};

// Creates the context, makes it current and loads GL 4.5. Throws std::runtime_error naming the back end
// and what it got when it cannot.
std::unique_ptr<GlContext> createContext(const ContextRequest& request);

}  // namespace engine
