// Checks of the host's GLSL (ContextDesc::surfaceDecodeGlsl, rsmDecodeGlsl) once the programs that include it
// have linked, so that a decode that would silently break the module is refused at Context::create.
//
// A decode reads the host's textures only through the module's samplers (slcGbuffer0..3, slcDepth,
// slcRsm0..3) and the frame's uniforms. A resource of its own (a storage or uniform block, an image, a sampler,
// an atomic counter, a plain uniform) would alias one of the module's bindings (a buffer at binding 0 writes
// over the VPLs) or read whatever state the host left bound (nobody sets a host uniform in a module program):
// it is refused, named with its binding and the module's resource at that binding. Which resources are the
// module's comes from its sources: every name on a line that declares a uniform or a buffer.
//
// A decode that never returns (an infinite loop) makes the compiler drop all that follows it, the program's
// output included: the program links, and the failure came later as a missing module uniform. Each program
// checked here names the output that must survive.
#pragma once

#include <glkit/gl.h>
#include <glkit/shader.h>

#include <set>
#include <string>
#include <vector>

namespace slc::detail {

// Every identifier on a line of `sources` that holds the word `uniform` or `buffer`.
std::set<std::string> declaredResourceNames(const std::vector<ShaderSource>& sources);

// Empty when the linked `program` declares nothing beyond `moduleNames` and still has its output (`output`
// of program interface `outputInterface`, e.g. GL_UNIFORM "outFiltered"); else the reason, naming the
// host's text as `decodeName`.
std::string checkHostProgram(GLuint program, const std::set<std::string>& moduleNames, const std::string& decodeName,
                             GLenum outputInterface, const char* output);

}  // namespace slc::detail
