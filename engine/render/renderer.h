// The engine's deferred renderer, one host of the SLC module:
//
//   G-buffer ─┬─► direct light (+ shadow map) ─┐
//             └─► slc::Context (RSM → VPLs → E) ─► composite: direct + (ρ/π)·E ─► tonemap ─► PNG / window
//
// Textures (W × H output, S = shadow size, R = RSM size):
//   gbuffer normal   RGBA32F  W×H  normal.xyz (world), perceptual roughness
//   gbuffer base     RGBA16F  W×H  base colour, metallic
//   gbuffer emissive RGBA16F  W×H  emissive, specular factor
//   depth            D32F     W×H
//   direct, E, final, indirect RGBA32F W×H;  display RGBA8 W×H
//   shadow map       D32F     S×S (2048²: 16 MiB)
//   RSM              RGBA32F ×2 + RGBA16F ×2 + D32F, R×R (512²: 5 MiB)
#pragma once

#include "gl/context.h"
#include "render/alpha_occlusion.h"
#include "scene/scene.h"

#include <slc/rsm.h>
#include <slc/slc.h>

#include <glkit/shader.h>
#include <glkit/timer.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace engine {

// The visibility the interactive and command-line samples (slc_render, slc_viewer) render with by default:
// stochastic shadow rays, the visible image. The module's slc::Settings and RenderSettings keep Off, so
// hosts, slc_bench's sweeps and the engine's tests are unchanged.
constexpr slc::Visibility kSampleVisibility = slc::Visibility::Rays;

struct RenderSettings {
    glm::ivec2 size{960, 540};
    float exposure = 1.0f;
    bool indirect = true;         // run the SLC module at all
    int shadowSize = 2048;        // spot and directional: S × S; point lights: a 3 × 2 atlas of (S/2)² faces
    int rsmSize = 0;              // likewise for the RSM; 0 = auto (resolvedRsmSize)
    float roughnessScale = 1.0f;  // multiplies every material's roughness (clamped to 1)
    // The frame's number (slc::FrameInputs::frameIndex): with slc.temporal = Accumulate, the history carries
    // on while it counts up by one a frame. The previous frame's view-projection is the renderer's own.
    std::uint32_t frameIndex = 0;
    slc::Settings slc;
};

// The RSM size a frame renders with: RenderSettings::rsmSize, or for 0 (auto) the smallest power of two
// of at least kMinAutoRsmSize whose square has a texel for every VPL site (the generator reads one texel
// per site, so more sites than texels would repeat texels): 512 up to 262,144 sites, 1024 for 2^20, 2048
// for 2^22.
constexpr int kMinAutoRsmSize = 512;
int resolvedRsmSize(const RenderSettings& settings);

// The frame's memory the renderer refuses beyond (its W × H targets above, the module's per-pixel
// textures and its history with accumulation), so that a huge --size fails up front naming it instead of
// allocating gigabytes and failing at an incomplete framebuffer. The GL limits (GL_MAX_TEXTURE_SIZE,
// GL_MAX_FRAMEBUFFER_WIDTH and _HEIGHT) are checked too.
constexpr std::size_t kFrameMemoryBudget = std::size_t(8) << 30;  // 8 GiB
// Bytes per pixel of a frame at these settings: the targets in the table at the top (120 B) and the
// module's (slc::contextBytesPerPixel: 32 B, 64 B with the glossy part written apart, more with glossy
// receivers, counters or accumulation).
std::size_t frameBytesPerPixel(const RenderSettings& settings);
// Throws std::runtime_error naming the limit when the frame's size passes the context's limits or its
// memory passes kFrameMemoryBudget. Renderer::render calls it before allocating.
void checkFrameSize(const RenderSettings& settings);

// The light's shadow-map / RSM faces: one for spot and directional lights, six (a cube) for point lights.
struct LightFace {
    glm::mat4 viewProj{1.0f};
    glm::vec3 axis{0.0f, 0.0f, -1.0f};  // the face's forward direction
    glm::vec4 rect{0, 0, 1, 1};         // offset and size in atlas UV
};

struct FrameTimes {
    std::vector<slc::PassTime> passes;  // engine and module passes, in frame order
    double totalMs = 0.0;
    // The engine's passes this frame did not need: "shadow (reused)", "rsm (reused)" when neither the scene
    // (geometry, materials, light) nor the light's targets changed since they were rendered.
    std::vector<std::string> skippedPasses;
};

// A float image with named channels, top row first.
struct ImageF {
    int width = 0, height = 0, channels = 0;
    std::vector<std::string> channelNames;
    std::vector<float> pixels;  // interleaved
    float at(int x, int y, int c) const {
        return pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * std::size_t(channels) + std::size_t(c)];
    }
};

struct SurfaceShader;  // renderer.cpp: the typed uniforms of the engine's programs
struct LightUniforms;

class Renderer {
public:
    // getProcAddress: the context's (GlContext::procAddress), for the module to load its own GL with.
    Renderer(ProcLoader getProcAddress, slc::TimingClock timing);
    ~Renderer();
    Renderer(const Renderer&) = delete;
    Renderer& operator=(const Renderer&) = delete;

    void setScene(const Scene& scene);
    // The camera alone (the shadow map, RSM and VPLs stay), and the light (a different light renders them anew).
    void setCamera(const Camera& camera) { mScene.camera = camera; }
    void setLight(const Light& light) {
        if (light != mScene.light) ++mLightGeneration;
        mScene.light = light;
    }
    // Makes the next frame render the shadow map and the RSM (and the module regenerate its VPLs) even if
    // nothing changed: for timing a full frame after a warm-up.
    void invalidateLight() { ++mLightGeneration; }
    const Scene& scene() const { return mScene; }
    FrameTimes render(const RenderSettings& settings);

    slc::Context& slc() { return *mSlc; }
    slc::TimingClock timingClock() const { return mClock; }
    ShaderLibrary& shaders() { return mShaders; }

    // Read-backs of the last frame (top row first).
    ImageF readRadiance();    // R G B: final linear radiance
    ImageF readDirect();      // R G B
    ImageF readIndirect();    // R G B: (ρ/π)·E
    ImageF readIrradiance();  // R G B: E
    ImageF readSpecular();    // R G B: L_s (slc::Settings::glossyReceivers; stale without it)
    ImageF readGbuffer();  // P.X P.Y P.Z N.X N.Y N.Z albedo.R albedo.G albedo.B roughness metallic mask F0.R F0.G F0.B
    std::vector<unsigned char> readDisplay();  // RGBA8
    GLuint displayTexture() const { return mDisplay.id(); }
    // The frame's textures by GL name, for debug views (formats in the table at the top of this file).
    GLuint gbufferNormalTexture() const { return mNormal.id(); }
    GLuint gbufferBaseTexture() const { return mBase.id(); }
    GLuint gbufferEmissiveTexture() const { return mEmissive.id(); }
    GLuint depthTexture() const { return mDepth.id(); }
    GLuint directTexture() const { return mDirect.id(); }
    GLuint indirectTexture() const { return mIndirect.id(); }
    GLuint finalTexture() const { return mFinal.id(); }
    glm::ivec2 size() const { return mSize; }
    // Debug view of `source` into the RGBA8 texture `target` (engine_view.comp's modes).
    void renderView(GLuint source, int mode, int channel, float exposure, GLuint target);

    const std::vector<LightFace>& lightFaces() const { return mFaces; }
    // The module inputs of the last frame and its output texture, so that tests and benchmarks can rerun
    // the module alone (other seeds, methods) on the same G-buffer and RSM.
    const slc::FrameInputs& slcInputs() const { return mSlcInputs; }
    // The GLSL the engine hands the module as ContextDesc::surfaceDecodeGlsl (for tests that make contexts
    // of their own over the engine's G-buffer).
    const std::string& surfaceDecodeGlsl() const { return mSurfaceDecode; }
    GLuint irradianceTexture() const { return mIrradiance.id(); }
    GLuint specularTexture() const { return mSpecular.id(); }

private:
    void ensureTargets(const RenderSettings& settings);
    struct TypedShaders;  // renderer.cpp: each program's typed uniforms
    void drawScene(const SurfaceShader& shader, bool shadowCastersOnly);
    void computeLightFaces();
    // The frame's passes, in order (render()).
    void gbufferPass(const RenderSettings& s, const glm::mat4& viewProj);
    void lightPasses(const RenderSettings& s, FrameTimes& times);
    void directPass(const RenderSettings& s, const glm::mat4& viewProj);
    std::vector<slc::PassTime> indirectPass(const RenderSettings& s, const glm::mat4& lastViewProj);
    void compositePass(const RenderSettings& s);
    void tonemapPass(const RenderSettings& s);
    void renderFaces(const SurfaceShader& shader, GLuint fbo, glm::ivec2 atlas, bool rsm, const glm::vec3& viewer);
    void setLightUniforms(const LightUniforms& uniforms);
    ImageF readRgb(GLuint texture, int width, int height);

    ProcLoader mGetProcAddress;
    slc::TimingClock mClock;
    std::unique_ptr<gl::PassTimer> mTimer;  // across frames: query timing resolves frames later
    ShaderLibrary mShaders;
    std::unique_ptr<TypedShaders> mTyped;
    std::unique_ptr<slc::Context> mSlc;
    Scene mScene;
    // Shadow map and RSM reuse: the generation changes with the scene, the light's target sizes and the
    // roughness scale; a pass whose generation is current is skipped. It is the module's rsmGeneration.
    std::uint64_t mLightGeneration = 1, mShadowGeneration = 0, mRsmGeneration = 0;
    float mLightRoughnessScale = 1.0f;
    RenderSettings mSettings;
    struct Draw {
        GLint baseVertex;
        GLsizei firstIndex, indexCount;
        int material;
    };
    std::vector<Draw> mDraws;
    gl::Buffer mVertices, mIndices;
    slc::Geometry mGeometry;         // the scene's triangles for visibility (FrameInputs::geometry)
    AlphaOcclusion mAlphaOcclusion;  // their alpha masks (FrameInputs::occlusion)
    std::string mOcclusionHook;      // ContextDesc::occlusionGlsl's text (engine_occlusion.glsl)
    std::string mSurfaceDecode;      // ContextDesc::surfaceDecodeGlsl's text
    gl::VertexArray mVao;
    glm::ivec2 mSize{0, 0};
    int mShadowSize = 0, mRsmSize = 0;
    bool mPointAtlas = false;
    gl::Texture mNormal, mBase, mEmissive, mDepth, mDirect, mIrradiance, mSpecular, mFinal, mIndirect, mDisplay;
    gl::Texture mShadow;
    std::unique_ptr<slc::Rsm> mRsm;  // the module's RSM helper, written by slcWriteRsm
    gl::Framebuffer mGbufferFbo, mShadowFbo;
    glm::mat4 mView{1.0f}, mProj{1.0f};
    glm::mat4 mLastViewProj{0.0f};  // the last frame's, for the module's reprojection (0: none yet)
    std::vector<LightFace> mFaces;
    float mFaceTexelArea = 0.0f;         // at RSM resolution, on the face plane at distance 1 (or world area)
    std::vector<gl::Texture> mTextures;  // the scene's, in Scene::textures order
    gl::Texture mWhite;                  // stands in for absent textures
    slc::FrameInputs mSlcInputs;
};

// The engine's embedded shaders (glsl/engine), and every program the engine builds from them.
std::vector<ShaderSource> engineShaderSources();
std::vector<ProgramDesc> engineProgramCatalog();

}  // namespace engine
