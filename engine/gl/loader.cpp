// The engine's glkit copy (engine::gl) binds to the engine's loader, which the contexts load.
#include "gl/context.h"

#include <glkit/gl.h>

namespace engine::gl {

void loadEntryPoints(ProcLoader loader) { loadGl(loader); }

// glad's table is the state: a DSA entry point is present exactly when a 4.5 context was loaded.
bool entryPointsLoaded() { return glCreateBuffers != nullptr; }

}  // namespace engine::gl
