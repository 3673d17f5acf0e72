// The smallest complete SLC host, quoted in docs/integrating.md; the build compiles it and
// ExampleGLTest runs it. A surfaceless EGL context, libepoxy for the host's GL, a G-buffer of one plane, an
// RSM of one lit surface above it (cleared to a constant here; a host renders it with slcWriteRsm), then E.
#include <epoxy/gl.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <slc/rsm.h>
#include <slc/slc.h>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>

GLuint texture(GLenum format, int w, int h, const float* value) {
    GLuint t;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, format, w, h);
    if (value) glClearTexImage(t, 0, format == GL_DEPTH_COMPONENT32F ? GL_DEPTH_COMPONENT : GL_RGBA, GL_FLOAT, value);
    return t;
}

int main() {
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    eglInitialize(display, nullptr, nullptr);
    eglBindAPI(EGL_OPENGL_API);
    const EGLint version[] = {EGL_CONTEXT_MAJOR_VERSION, 4, EGL_CONTEXT_MINOR_VERSION, 5, EGL_NONE};
    EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, version);
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context);
    const auto loader = reinterpret_cast<slc::ProcLoader>(eglGetProcAddress);

    const float up[4] = {0, 1, 0, 0}, planeDepth = 0.9596f;  // G-buffer: the plane y = 0
    slc::FrameInputs in;
    in.size = {64, 64};
    in.gbuffer[0] = texture(GL_RGBA16F, 64, 64, up);
    in.depth = texture(GL_DEPTH_COMPONENT32F, 64, 64, &planeDepth);
    in.view = glm::lookAt(glm::vec3(0, 2, 0), glm::vec3(0), glm::vec3(0, 0, -1));
    in.proj = glm::perspective(1.0f, 1.0f, 0.1f, 10.0f);
    in.light = {slc::LightType::Point, {0, 0.1f, 0}, {0, 1, 0}};  // under the lit surface

    slc::ContextDesc desc;
    desc.getProcAddress = loader;
    desc.surfaceDecodeGlsl = R"(SlcSurface slcDecodeSurface(ivec2 pixel) {  // the host's G-buffer layout
        SlcSurface s = slcDefaultSurface();
        float depth = texelFetch(slcDepth, pixel, 0).r;
        s.valid = depth < 1.0;
        s.position = slcReconstructPosition(pixel, depth);
        s.normal = normalize(texelFetch(slcGbuffer0, pixel, 0).xyz);
        return s;
    })";
    const auto slcContext = slc::Context::create(desc);
    slc::Rsm rsm(loader, {32, 32});  // every texel: a white surface at y = 0.3 facing down, 1 mW
    const float texel[4][4] = {{0, 0.3f, 0, 1}, {0, -1, 0, 1}, {1e-3f, 1e-3f, 1e-3f, 0}, {1, 1, 1, 1}};
    for (int i = 0; i < 4; ++i) glClearTexImage(rsm.texture(i), 0, GL_RGBA, GL_FLOAT, texel[i]);
    rsm.fill(in);

    const GLuint irradiance = texture(GL_RGBA32F, 64, 64, nullptr);
    slcContext->render(in, slc::Settings{}, irradiance);  // zero = default: tiled, ellipsoid, K = 8
    float e[4], visible[4];
    glGetTextureSubImage(irradiance, 0, 32, 32, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof e, e);
    std::printf("E at the centre: %g W/m^2\n", e[0]);

    // Visibility: the host's triangles by GL buffer name (the plane's two), a shadow ray per contributing VPL.
    const float corners[] = {-9, 0, -9, 9, 0, -9, 9, 0, 9, -9, 0, 9};
    const GLuint indices[] = {0, 1, 2, 0, 2, 3};
    GLuint buffers[2];
    glCreateBuffers(2, buffers);
    glNamedBufferStorage(buffers[0], sizeof corners, corners, 0);
    glNamedBufferStorage(buffers[1], sizeof indices, indices, 0);
    slc::GeometryMesh plane;  // packed positions, 32-bit indices, world space
    plane.positions = buffers[0], plane.vertexCount = 4, plane.indices = buffers[1], plane.indexCount = 6;
    in.geometry = {{plane}, 1};  // version 1: bump it when the triangles change
    slc::Settings settings;
    settings.visibility = slc::Visibility::Exact;
    slcContext->render(in, settings, irradiance);
    glGetTextureSubImage(irradiance, 0, 32, 32, 0, 1, 1, 1, GL_RGBA, GL_FLOAT, sizeof visible, visible);
    std::printf("E with visibility: %g W/m^2 (the plane hides no VPL from itself)\n", visible[0]);
    return e[0] > 0.0f && visible[0] == e[0] ? 0 : 1;
}
