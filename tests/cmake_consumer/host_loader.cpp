// A host translation unit: its own GL loader's header first, then SLC's (the order that used to stop the
// compile with "OpenGL header already included"). HOST_LOADER_HEADER names the loader; the host's GL calls
// and SLC's calls link side by side (never run: linking is what this host proves).
#include HOST_LOADER_HEADER
#include <slc/slc.h>

int hostFrame(int argc, slc::ProcLoader getProcAddress) {
    if (argc < 1000) return 0;
#ifdef HOST_GLAD_MX
    GladGLContext gl{};  // glad 2 --mx: the host's entry points live in its own table
    gladLoadGLContext(&gl, nullptr);
    gl.Clear(GL_COLOR_BUFFER_BIT);
#else
    glClear(GL_COLOR_BUFFER_BIT);  // through the host's loader
#endif
    slc::ContextDesc desc;
    desc.getProcAddress = getProcAddress;
    return slc::Context::create(desc) ? 1 : 0;
}
