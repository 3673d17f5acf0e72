// The module's binding of its glkit copy to its own loader: glad 2 with every symbol prefixed slc_
// (modules/glad/glad.cmake), so a host's loader, whatever it is, never meets it.
#include <glkit/gl.h>

#include <sstream>
#include <stdexcept>

namespace slc::gl {

namespace {
GLADapiproc callHostLoader(void* userptr, const char* name) {
    const ProcLoader loader = *static_cast<const ProcLoader*>(userptr);
    return reinterpret_cast<GLADapiproc>(loader(name));
}
}  // namespace

void loadEntryPoints(ProcLoader loader) {
    if (!loader) throw std::runtime_error("no get-proc function to load GL with");
    const int version = slc_gladLoadGLUserPtr(callHostLoader, &loader);
    if (version == 0)
        throw std::runtime_error("could not load any GL entry point through the context's get-proc function");
    const int major = GLAD_VERSION_MAJOR(version), minor = GLAD_VERSION_MINOR(version);
    if (major < 4 || (major == 4 && minor < 5)) {
        std::ostringstream message;
        message << "GL 4.5 core is required, the context offers " << major << "." << minor;
        if (const GLubyte* text = glGetString ? glGetString(GL_VERSION) : nullptr)
            message << " (\"" << reinterpret_cast<const char*>(text) << "\")";
        throw std::runtime_error(message.str());
    }
}

// glad's table is the state: a DSA entry point is present exactly when a 4.5 context was loaded.
bool entryPointsLoaded() { return glCreateBuffers != nullptr; }

}  // namespace slc::gl
