// slc_host_minimal: a deferred renderer that is not SLC's engine, taking SLC as any foreign host would.
//
//   libepoxy under EGL (surfaceless) loads GL; glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) with a
//   reversed-Z, infinite-far projection; a G-buffer of octahedral normals (RG16F), albedo (RGBA8) and depth
//   (position from depth); a point light whose RSM is a 3 × 2 atlas of cube faces in slc::Rsm, written by
//   slcWriteRsm. Its own draw after SLC (direct light) relies on state it set once per frame.
//
// Run: slc_host_minimal. It renders every method (frame to frame, one Context), without and with visibility
// (its vertex buffer as slc::FrameInputs::geometry), and checks that E is finite, non-zero on the lit scene
// and bit-identical across the roulette methods (reference is their expectation, without roulette), and
// that its own draw after render() is
// bit-identical to the same draw in a frame without SLC. Exit 0 when all holds. The SLC-specific lines sit
// between "SLC {" and "SLC }" comments (docs/integrating.md counts them).
#include <epoxy/gl.h>
#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <slc/rsm.h>
#include <slc/slc.h>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr int kWidth = 160, kHeight = 120, kFace = 64;
const glm::vec3 kLightPosition(0.2f, 1.4f, 0.3f);
const glm::vec3 kLightIntensity(3.0f);  // W/sr

struct Vertex {
    glm::vec3 position, normal, albedo;
};

// A corner: white floor, red back wall, green left wall.
std::vector<Vertex> cornerScene() {
    std::vector<Vertex> v;
    auto quad = [&](glm::vec3 o, glm::vec3 u, glm::vec3 w, glm::vec3 albedo) {
        const glm::vec3 n = glm::normalize(glm::cross(u, w));
        for (glm::vec3 p : {o, o + u, o + u + w, o, o + u + w, o + w}) v.push_back({p, n, albedo});
    };
    quad({-1, 0, 1}, {2, 0, 0}, {0, 0, -2}, glm::vec3(0.8f));
    quad({-1, 0, -1}, {2, 0, 0}, {0, 2, 0}, {0.8f, 0.2f, 0.2f});
    quad({-1, 0, 1}, {0, 0, -2}, {0, 2, 0}, {0.2f, 0.8f, 0.2f});
    return v;
}

std::string readFile(const std::string& path) {
    std::ifstream file(path);
    if (!file) throw std::runtime_error("cannot read " + path);
    std::stringstream text;
    text << file.rdbuf();
    return text.str();
}

GLuint program(const std::string& vertex, const std::string& fragment) {
    const GLuint p = glCreateProgram();
    for (const auto& [stage, text] : {std::pair{GL_VERTEX_SHADER, vertex}, std::pair{GL_FRAGMENT_SHADER, fragment}}) {
        const GLuint s = glCreateShader(stage);
        const std::string full = "#version 450 core\n" + text;
        const char* source = full.c_str();
        glShaderSource(s, 1, &source, nullptr);
        glCompileShader(s);
        GLint ok = 0;
        glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            char log[2048];
            glGetShaderInfoLog(s, sizeof log, nullptr, log);
            throw std::runtime_error(std::string("host shader: ") + log);
        }
        glAttachShader(p, s);
        glDeleteShader(s);
    }
    glLinkProgram(p);
    return p;
}

const char* kVertex = R"(
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 albedo;
uniform mat4 viewProj;
out vec3 vPosition, vNormal, vAlbedo;
void main() { vPosition = position; vNormal = normal; vAlbedo = albedo; gl_Position = viewProj * vec4(position, 1.0); }
)";

const char* kGbufferFragment = R"(
in vec3 vPosition, vNormal, vAlbedo;
layout(location = 0) out vec2 outNormal;   // octahedral
layout(location = 1) out vec4 outAlbedo;
vec2 octEncode(vec3 n) {
    n /= abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = n.xy;
    if (n.z < 0.0) e = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return e;
}
void main() { outNormal = octEncode(normalize(vNormal)); outAlbedo = vec4(vAlbedo, 1.0); }
)";

// The host's own draw: direct light of the point light (no shadows), into its final target.
const char* kDirectFragment = R"(
in vec3 vPosition, vNormal, vAlbedo;
uniform vec3 lightPosition, lightIntensity;
layout(location = 0) out vec4 outColor;
void main() {
    vec3 d = lightPosition - vPosition;
    outColor = vec4(vAlbedo / 3.14159265 * lightIntensity * max(dot(normalize(vNormal), normalize(d)), 0.0) / dot(d, d), 1.0);
}
)";

// SLC {
// The module reads this host's G-buffer through its own decode: octahedral normals, position from a
// reversed-Z, zero-to-one depth (background = 0).
const char* kSurfaceDecode = R"(
vec3 octDecode(vec2 e) {
    vec3 n = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (n.z < 0.0) n.xy = (1.0 - abs(n.yx)) * vec2(n.x >= 0.0 ? 1.0 : -1.0, n.y >= 0.0 ? 1.0 : -1.0);
    return normalize(n);
}
SlcSurface slcDecodeSurface(ivec2 pixel) {
    SlcSurface s = slcDefaultSurface();
    float depth = texelFetch(slcDepth, pixel, 0).r;
    if (depth <= 0.0) return s;
    vec2 ndc = (vec2(pixel) + 0.5) / vec2(slcSize) * 2.0 - 1.0;
    vec4 world = slcFrame.inverseViewProj * vec4(ndc, depth, 1.0);  // GL_ZERO_TO_ONE: NDC z = depth
    s.valid = true;
    s.position = world.xyz / world.w;
    s.normal = octDecode(texelFetch(slcGbuffer0, pixel, 0).xy);
    return s;
}
)";

// The RSM pass: slcWriteRsm and slcRsmTexelFlux from the installed slc_rsm_write.glsl.
std::string rsmFragment() {
    return readFile(std::string(SLC_GLSL_DIR) + "/slc/slc_rsm_write.glsl") + R"(
in vec3 vPosition, vNormal, vAlbedo;
uniform vec3 lightPosition, lightIntensity, faceAxis;
uniform float texelArea;
void main() {
    vec3 n = normalize(vNormal);
    if (dot(n, lightPosition - vPosition) < 0.0) n = -n;  // two-sided: towards the light
    vec3 flux = slcRsmTexelFlux(false, vPosition, lightPosition, faceAxis, lightIntensity, texelArea);
    slcWriteRsm(vPosition, n, 1.0, flux, 0.0, vAlbedo, 1.0);
}
)";
}
// SLC }

GLuint texture(GLenum format, int w, int h) {
    GLuint t = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &t);
    glTextureStorage2D(t, 1, format, w, h);
    glTextureParameteri(t, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTextureParameteri(t, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    return t;
}

GLuint framebuffer(std::vector<GLuint> colors, GLuint depth) {
    GLuint f = 0;
    glCreateFramebuffers(1, &f);
    std::vector<GLenum> buffers;
    for (std::size_t i = 0; i < colors.size(); ++i) {
        glNamedFramebufferTexture(f, GLenum(GL_COLOR_ATTACHMENT0 + i), colors[i], 0);
        buffers.push_back(GLenum(GL_COLOR_ATTACHMENT0 + i));
    }
    glNamedFramebufferTexture(f, GL_DEPTH_ATTACHMENT, depth, 0);
    glNamedFramebufferDrawBuffers(f, GLsizei(buffers.size()), buffers.data());
    if (glCheckNamedFramebufferStatus(f, GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
        throw std::runtime_error("host framebuffer incomplete");
    return f;
}

std::vector<float> read(GLuint t, int w, int h) {
    std::vector<float> out(std::size_t(w) * std::size_t(h) * 4);
    glGetTextureImage(t, 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(float)), out.data());
    return out;
}

void makeEglContext() {
    EGLDisplay display = eglGetPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display == EGL_NO_DISPLAY || !eglInitialize(display, nullptr, nullptr) || !eglBindAPI(EGL_OPENGL_API))
        throw std::runtime_error("no surfaceless EGL display");
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count == 0)
        throw std::runtime_error("no EGL config");
    const EGLint contextAttribs[] = {
        EGL_CONTEXT_MAJOR_VERSION,           4,       EGL_CONTEXT_MINOR_VERSION, 5, EGL_CONTEXT_OPENGL_PROFILE_MASK,
        EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
    if (context == EGL_NO_CONTEXT || !eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
        throw std::runtime_error("no GL 4.5 core context");
}

// Reversed Z, infinite far, zero-to-one: NDC z = near / view depth (1 at the near plane, 0 at infinity).
glm::mat4 reversedInfinitePerspective(float fovY, float aspect, float near) {
    const float f = 1.0f / std::tan(fovY / 2.0f);
    glm::mat4 p(0.0f);
    p[0][0] = f / aspect;
    p[1][1] = f;
    p[2][3] = -1.0f;
    p[3][2] = near;
    return p;
}

// One frame of the host (with or without SLC's E, by method and visibility): the final colour it drew.
using HostFrame = std::function<std::vector<float>(bool withSlc, slc::Method, slc::Visibility)>;

// Every method and visibility mode: E finite and lighting every scene pixel, the host's own draw unchanged
// by the SLC call, and every roulette method's E equal to tiled's. Prints a line each; the exit status.
int checkEveryMethod(const HostFrame& frame, GLuint irradiance, GLuint albedo) {
    const std::vector<float> withoutSlc = frame(false, slc::Method::Tiled, slc::Visibility::Off);
    int failures = 0;
    for (slc::Visibility visibility : slc::allValues<slc::Visibility>()) {
        std::vector<float> firstE;
        for (slc::Method method : slc::allValues<slc::Method>()) {
            const std::vector<float> own = frame(true, method, visibility);
            const std::vector<float> e = read(irradiance, kWidth, kHeight);
            const std::vector<float> surfaces = read(albedo, kWidth, kHeight);
            int lit = 0, covered = 0, bad = 0;
            for (std::size_t p = 0; p < e.size(); p += 4) {
                for (int c = 0; c < 3; ++c) bad += std::isfinite(e[p + c]) ? 0 : 1;
                if (surfaces[p + 3] > 0.0f) {
                    ++covered;
                    lit += e[p] > 0.0f ? 1 : 0;
                }
            }
            const bool ownUnchanged = own == withoutSlc;
            // Every roulette method gives the same E for a seed; `reference` (no roulette) is their expectation.
            const bool roulette = method != slc::Method::Reference;
            const bool identical = !roulette || firstE.empty() || e == firstE;
            if (roulette && firstE.empty()) firstE = e;
            const bool ok = bad == 0 && covered > 0 && lit == covered && ownUnchanged && identical;
            std::printf(
                "%-10s visibility %-5s E finite: %s, lit %d of %d scene pixels, own draw unchanged: %s, "
                "E as tiled's: %s\n",
                slc::toString(method), slc::toString(visibility), bad == 0 ? "yes" : "NO", lit, covered,
                ownUnchanged ? "yes" : "NO", roulette ? (identical ? "yes" : "NO") : "(reference: no roulette)");
            failures += ok ? 0 : 1;
        }
    }
    const GLenum error = glGetError();
    if (error != GL_NO_ERROR) {
        std::printf("GL error 0x%x\n", error);
        ++failures;
    }
    std::printf("slc_host_minimal: %s\n", failures == 0 ? "ok" : "FAILED");
    return failures == 0 ? 0 : 1;
}

int run() {
    makeEglContext();
    const std::vector<Vertex> vertices = cornerScene();
    GLuint vbo = 0, vao = 0;
    glCreateBuffers(1, &vbo);
    glNamedBufferStorage(vbo, GLsizeiptr(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
    glCreateVertexArrays(1, &vao);
    glVertexArrayVertexBuffer(vao, 0, vbo, 0, sizeof(Vertex));
    for (GLuint a = 0; a < 3; ++a) {
        glEnableVertexArrayAttrib(vao, a);
        glVertexArrayAttribFormat(vao, a, 3, GL_FLOAT, GL_FALSE, GLuint(a * sizeof(glm::vec3)));
        glVertexArrayAttribBinding(vao, a, 0);
    }
    const GLuint gbufferProgram = program(kVertex, kGbufferFragment), directProgram = program(kVertex, kDirectFragment);
    const GLuint normals = texture(GL_RG16F, kWidth, kHeight), albedo = texture(GL_RGBA8, kWidth, kHeight);
    const GLuint depth = texture(GL_DEPTH_COMPONENT32F, kWidth, kHeight),
                 finalColor = texture(GL_RGBA32F, kWidth, kHeight);
    const GLuint gbuffer = framebuffer({normals, albedo}, depth), finalTarget = framebuffer({finalColor}, depth);
    const GLuint irradiance = texture(GL_RGBA32F, kWidth, kHeight);

    const glm::mat4 view = glm::lookAt(glm::vec3(0.0f, 0.9f, 2.6f), glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0, 1, 0));
    const glm::mat4 proj = reversedInfinitePerspective(glm::radians(60.0f), float(kWidth) / float(kHeight), 0.05f);
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);

    // SLC {
    auto loader = reinterpret_cast<slc::ProcLoader>(eglGetProcAddress);
    slc::ContextDesc desc;
    desc.getProcAddress = loader;
    desc.surfaceDecodeGlsl = kSurfaceDecode;
    desc.surfaceDecodeName = "slc_host_minimal octahedral decode";
    const std::unique_ptr<slc::Context> slcContext = slc::Context::create(desc);
    slc::Rsm rsm(loader, {3 * kFace, 2 * kFace}, "host");
    const GLuint rsmProgram = program(kVertex, rsmFragment());
    const glm::mat4 faceProj = glm::perspectiveRH_ZO(glm::radians(90.0f), 1.0f, 0.05f, 20.0f);
    // SLC }

    // One frame: G-buffer, RSM, then (withSlc) E, then the host's own draw with the state it set up.
    auto frame = [&](bool withSlc, slc::Method method, slc::Visibility visibility) {
        glBindVertexArray(vao);
        glEnable(GL_DEPTH_TEST);
        glCullFace(GL_BACK);  // the scene is two-sided (culling off), but the host keeps its cull mode
        glBindFramebuffer(GL_FRAMEBUFFER, gbuffer);
        glViewport(0, 0, kWidth, kHeight);
        glClearDepth(0.0);  // reversed Z
        glDepthFunc(GL_GREATER);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glUseProgram(gbufferProgram);
        glUniformMatrix4fv(glGetUniformLocation(gbufferProgram, "viewProj"), 1, GL_FALSE, glm::value_ptr(proj * view));
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));

        // SLC {
        rsm.clear();
        glBindFramebuffer(GL_FRAMEBUFFER, rsm.framebuffer());
        glDepthFunc(GL_LESS);
        glUseProgram(rsmProgram);
        glUniform3fv(glGetUniformLocation(rsmProgram, "lightPosition"), 1, glm::value_ptr(kLightPosition));
        glUniform3fv(glGetUniformLocation(rsmProgram, "lightIntensity"), 1, glm::value_ptr(kLightIntensity));
        glUniform1f(glGetUniformLocation(rsmProgram, "texelArea"), slc::rsmTexelArea(faceProj, {kFace, kFace}));
        const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (int f = 0; f < 6; ++f) {
            const glm::vec3 up = std::abs(axes[f].y) > 0.5f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0);
            const glm::mat4 faceView = glm::lookAt(kLightPosition, kLightPosition + axes[f], up);
            glUniformMatrix4fv(glGetUniformLocation(rsmProgram, "viewProj"), 1, GL_FALSE,
                               glm::value_ptr(faceProj * faceView));
            glUniform3fv(glGetUniformLocation(rsmProgram, "faceAxis"), 1, glm::value_ptr(axes[f]));
            glViewport((f % 3) * kFace, (f / 3) * kFace, kFace, kFace);
            glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));
        }
        // SLC }

        // The host's main-pass state, set once: the SLC call below must leave all of it as it is.
        glBindFramebuffer(GL_FRAMEBUFFER, finalTarget);
        glViewport(0, 0, kWidth, kHeight);
        glDepthFunc(GL_GEQUAL);
        glUseProgram(directProgram);
        glUniformMatrix4fv(glGetUniformLocation(directProgram, "viewProj"), 1, GL_FALSE, glm::value_ptr(proj * view));
        glUniform3fv(glGetUniformLocation(directProgram, "lightPosition"), 1, glm::value_ptr(kLightPosition));
        glUniform3fv(glGetUniformLocation(directProgram, "lightIntensity"), 1, glm::value_ptr(kLightIntensity));
        const float black[4] = {0, 0, 0, 0};
        glClearBufferfv(GL_COLOR, 0, black);

        if (withSlc) {
            // SLC {
            slc::FrameInputs in;
            in.gbuffer[0] = normals;
            in.depth = depth;
            in.view = view;
            in.proj = proj;
            in.size = {kWidth, kHeight};
            rsm.fill(in);
            in.light.type = slc::LightType::Point;
            in.light.position = kLightPosition;
            in.sceneVplKinds = slc::VplKinds::Diffuse;  // the corner has no glossy surface
            // The occluders for visibility: the host's own vertex buffer, three vertices a triangle.
            slc::GeometryMesh corner;
            corner.positions = vbo;
            corner.positionStride = sizeof(Vertex);
            corner.vertexCount = GLuint(vertices.size());
            in.geometry.meshes = {corner};
            in.geometry.version = 1;  // the corner never changes
            slc::Settings settings;
            settings.method = method;
            settings.visibility = visibility;
            settings.vplSites = 4096;
            slcContext->render(in, settings, irradiance);
            // SLC }
        }
        glDrawArrays(GL_TRIANGLES, 0, GLsizei(vertices.size()));  // the host's own draw
        return read(finalColor, kWidth, kHeight);
    };

    return checkEveryMethod(frame, irradiance, albedo);
}

}  // namespace

int main() {
    try {
        return run();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "slc_host_minimal: %s\n", e.what());
        return 1;
    }
}
