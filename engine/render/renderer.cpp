#include "render/renderer.h"

#include "render/engine_shared.h"

#include <slc/shared.h>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace engine {

// Typed shader wrappers, one per program (Renderer::shader makes each once, right after its program links):
// every location is looked up once, and a uniform a program lacks is an error naming both. Uniforms that
// only some permutations keep are made with inPermutation.
struct LightUniforms {  // engine_light.glsl; inPermutation: in a program only some of whose permutations light
    LightUniforms(const gl::Program& p, bool inPermutation)
        : type(make<GLint>(p, "lightType", inPermutation)),
          position(make<glm::vec3>(p, "lightPosition", inPermutation)),
          direction(make<glm::vec3>(p, "lightDirection", inPermutation)),
          radiance(make<glm::vec3>(p, "lightRadiance", inPermutation)),
          cone(make<glm::vec2>(p, "lightCone", inPermutation)) {}
    gl::Uniform<GLint> type;
    gl::Uniform<glm::vec3> position, direction, radiance;
    gl::Uniform<glm::vec2> cone;

private:
    template <class T> static gl::Uniform<T> make(const gl::Program& p, const char* name, bool inPermutation) {
        return inPermutation ? gl::Uniform<T>::inPermutation(p, name) : gl::Uniform<T>(p, name);
    }
};
struct SurfaceShader {  // engine_mesh.vert + engine_surface.frag: the G-buffer, the shadow map and the RSM
    explicit SurfaceShader(const gl::Program& p)
        : id(p.id()), light(p, true), viewProj(p, "viewProj"),
          viewerPosition(gl::Uniform<glm::vec3>::inPermutation(p, "viewerPosition")),
          baseColor(gl::Uniform<glm::vec3>::inPermutation(p, "baseColor")),
          baseAlpha(gl::Uniform<float>::inPermutation(p, "baseAlpha")),
          metallic(gl::Uniform<float>::inPermutation(p, "metallic")),
          roughness(gl::Uniform<float>::inPermutation(p, "roughness")),
          specular(gl::Uniform<float>::inPermutation(p, "specular")),
          emissive(gl::Uniform<glm::vec3>::inPermutation(p, "emissive")),
          alphaCutoff(gl::Uniform<float>::inPermutation(p, "alphaCutoff")),
          normalScale(gl::Uniform<float>::inPermutation(p, "normalScale")),
          hasTexture(gl::Uniform<glm::ivec4>::inPermutation(p, "hasTexture")),
          uvLinear(gl::Uniform<glm::vec4>::inPermutation(p, "uvLinear")),
          uvOffset(gl::Uniform<glm::vec2>::inPermutation(p, "uvOffset")),
          uvSet(gl::Uniform<glm::ivec4>::inPermutation(p, "uvSet")),
          rsmTexelArea(gl::Uniform<float>::inPermutation(p, "rsmTexelArea")),
          rsmFaceAxis(gl::Uniform<glm::vec3>::inPermutation(p, "rsmFaceAxis")) {}
    GLuint id;
    LightUniforms light;  // the RSM's permutation only
    gl::Uniform<glm::mat4> viewProj;
    gl::Uniform<glm::vec3> viewerPosition, baseColor;
    gl::Uniform<float> baseAlpha, metallic, roughness, specular;
    gl::Uniform<glm::vec3> emissive;
    gl::Uniform<float> alphaCutoff, normalScale;
    gl::Uniform<glm::ivec4> hasTexture;
    gl::Uniform<glm::vec4> uvLinear;  // [4], per texture slot: its 2x2 as the columns (x, y), (z, w)
    gl::Uniform<glm::vec2> uvOffset;  // [4], per texture slot
    gl::Uniform<glm::ivec4> uvSet;    // per texture slot: its TEXCOORD set (0 or 1)
    gl::Uniform<float> rsmTexelArea;  // the RSM's permutation only
    gl::Uniform<glm::vec3> rsmFaceAxis;
};
struct DirectShader {  // engine_direct.comp
    explicit DirectShader(const gl::Program& p)
        : id(p.id()), light(p, false), inverseViewProj(p, "inverseViewProj"), faceViewProj(p, "lightFaceViewProj"),
          faceRect(p, "lightFaceRect"), faceCount(p, "lightFaceCount"), cameraPosition(p, "cameraPosition"),
          size(p, "size"), shadowBias(p, "shadowBias") {}
    GLuint id;
    LightUniforms light;
    gl::Uniform<glm::mat4> inverseViewProj, faceViewProj;  // faceViewProj and faceRect: arrays of the faces
    gl::Uniform<glm::vec4> faceRect;
    gl::Uniform<GLint> faceCount;
    gl::Uniform<glm::vec3> cameraPosition;
    gl::Uniform<glm::ivec2> size;
    gl::Uniform<float> shadowBias;
};
struct CompositeShader {  // engine_composite.comp
    explicit CompositeShader(const gl::Program& p)
        : id(p.id()), size(p, "size"), indirectEnabled(p, "indirectEnabled"), specularEnabled(p, "specularEnabled") {}
    GLuint id;
    gl::Uniform<glm::ivec2> size;
    gl::Uniform<bool> indirectEnabled, specularEnabled;
};
struct TonemapShader {  // engine_tonemap.comp
    explicit TonemapShader(const gl::Program& p) : id(p.id()), size(p, "size"), exposure(p, "exposure") {}
    GLuint id;
    gl::Uniform<glm::ivec2> size;
    gl::Uniform<float> exposure;
};
struct ViewShader {  // engine_view.comp
    explicit ViewShader(const gl::Program& p)
        : id(p.id()), size(p, "size"), mode(p, "mode"), channel(p, "channel"), exposure(p, "exposure") {}
    GLuint id;
    gl::Uniform<glm::ivec2> size;
    gl::Uniform<GLint> mode, channel;
    gl::Uniform<float> exposure;
};

namespace {

// Each program's wrapper, made on its first use (the library keeps programs alive and in place: the renderer
// adds its sources once, when it is made).
template <class Shader> const Shader& typed(std::map<const gl::Program*, Shader>& cache, const gl::Program& program) {
    auto found = cache.find(&program);
    if (found == cache.end()) found = cache.emplace(&program, Shader(program)).first;
    return found->second;
}

}  // namespace

struct Renderer::TypedShaders {
    std::map<const gl::Program*, SurfaceShader> surface;
    std::map<const gl::Program*, DirectShader> direct;
    std::map<const gl::Program*, CompositeShader> composite;
    std::map<const gl::Program*, TonemapShader> tonemap;
    std::map<const gl::Program*, ViewShader> view;
};

namespace {

std::string findSource(const std::vector<ShaderSource>& sources, const char* path) {
    for (const ShaderSource& s : sources)
        if (std::string(s.path) == path) return s.text;
    throw std::runtime_error(std::string("embedded shader missing: ") + path);
}

ProgramDesc gbufferProgram() {
    return ProgramDesc::rasterStages("engine/engine_mesh.vert", "engine/engine_surface.frag", "gbuffer");
}
ProgramDesc shadowProgram() {
    return ProgramDesc::rasterStages("engine/engine_mesh.vert", "engine/engine_surface.frag", "shadow map")
        .define("ENGINE_DEPTH", 1);
}
ProgramDesc rsmProgram() {
    return ProgramDesc::rasterStages("engine/engine_mesh.vert", "engine/engine_surface.frag", "reflective shadow map")
        .define("ENGINE_RSM", 1);
}
ProgramDesc directProgram() { return ProgramDesc::computeStage("engine/engine_direct.comp", "direct light"); }
ProgramDesc compositeProgram() { return ProgramDesc::computeStage("engine/engine_composite.comp", "composite"); }
ProgramDesc tonemapProgram() { return ProgramDesc::computeStage("engine/engine_tonemap.comp", "tonemap"); }
ProgramDesc viewProgram() { return ProgramDesc::computeStage("engine/engine_view.comp", "debug view"); }

void dispatchOver(glm::ivec2 size) {
    const int group = shared::ENGINE_GROUP;
    glDispatchCompute(GLuint((size.x + group - 1) / group), GLuint((size.y + group - 1) / group), 1);
}
}  // namespace

std::vector<ProgramDesc> engineProgramCatalog() {
    return {gbufferProgram(),   shadowProgram(),  rsmProgram(), directProgram(),
            compositeProgram(), tonemapProgram(), viewProgram()};
}

Renderer::Renderer(ProcLoader getProcAddress, slc::TimingClock timing)
    : mGetProcAddress(getProcAddress), mTyped(std::make_unique<TypedShaders>()) {
    const std::vector<ShaderSource> engineSources = engineShaderSources();
    mShaders.add(engineSources);
    // The decode sees the engine's constants (its depth convention) through the shared header's text: the
    // module compiles the decode without the engine's includes.
    mSurfaceDecode = findSource(engineSources, "engine/engine_shared.glsl") +
                     findSource(engineSources, "engine/engine_surface_decode.glsl");
    mOcclusionHook = findSource(engineSources, "engine/engine_occlusion.glsl");
    slc::ContextDesc desc;
    desc.getProcAddress = getProcAddress;
    desc.surfaceDecodeGlsl = mSurfaceDecode.c_str();
    desc.occlusionGlsl = mOcclusionHook.c_str();
    desc.occlusionName = "engine_occlusion.glsl";
    desc.timing = timing;
    desc.label = "slc";
    mSlc = slc::Context::create(desc);
    mClock = mSlc->timingClock();
    mTimer = std::make_unique<gl::PassTimer>(mClock == slc::TimingClock::Query ? gl::PassTimer::Clock::Query
                                                                               : gl::PassTimer::Clock::Finish);
    mVao = gl::VertexArray("scene vertex array");
}

Renderer::~Renderer() = default;

void Renderer::setScene(const Scene& scene) {
    mScene = scene;
    ++mLightGeneration;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    mDraws.clear();
    for (const Mesh& mesh : scene.meshes) {
        if (mesh.material < 0 || std::size_t(mesh.material) >= scene.materials.size())
            throw std::runtime_error("mesh '" + mesh.name + "' uses material " + std::to_string(mesh.material) +
                                     " of " + std::to_string(scene.materials.size()));
        mDraws.push_back(
            {GLint(vertices.size()), GLsizei(indices.size()), GLsizei(mesh.indices.size()), mesh.material});
        vertices.insert(vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
        indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
    }
    mVertices = gl::Buffer("scene vertices", vertices.size() * sizeof(Vertex), vertices.data(), 0);
    mIndices = gl::Buffer("scene indices", indices.size() * sizeof(std::uint32_t), indices.data(), 0);
    glVertexArrayVertexBuffer(mVao.id(), 0, mVertices.id(), 0, sizeof(Vertex));
    glVertexArrayElementBuffer(mVao.id(), mIndices.id());
    // Visibility's occluders: what the shadow map draws (every mesh but the light's own emitter), from the
    // same buffers, by draw.
    static_assert(offsetof(Vertex, position) == 0, "the module reads a vertex's position as its first three floats");
    mGeometry.meshes.clear();
    std::vector<int> occluders;  // the scene's meshes in mGeometry's order
    for (std::size_t i = 0; i < mDraws.size(); ++i) {
        if (!scene.meshes[i].castsShadow) continue;
        occluders.push_back(int(i));
        slc::GeometryMesh m;
        m.positions = mVertices.id();
        m.positionOffset = std::size_t(mDraws[i].baseVertex) * sizeof(Vertex);
        m.positionStride = sizeof(Vertex);
        m.vertexCount = std::uint32_t(scene.meshes[i].vertices.size());
        m.indices = mIndices.id();
        m.indexOffset = std::size_t(mDraws[i].firstIndex) * sizeof(std::uint32_t);
        m.indexCount = std::uint32_t(mDraws[i].indexCount);
        // Only alpha-tested materials ask the occlusion hook (engine_occlusion.glsl).
        const int material = scene.meshes[i].material;
        m.opaque = material < 0 || std::size_t(material) >= scene.materials.size() ||
                   scene.materials[std::size_t(material)].alphaMode != AlphaMode::Mask;
        mGeometry.meshes.push_back(m);
    }
    mGeometry.version = mLightGeneration;
    mAlphaOcclusion.build(scene, occluders, mScene.log);
    const struct {
        int location;
        GLint components;
        std::size_t offset;
    } attributes[] = {{shared::ENGINE_LOCATION_POSITION, 3, offsetof(Vertex, position)},
                      {shared::ENGINE_LOCATION_NORMAL, 3, offsetof(Vertex, normal)},
                      {shared::ENGINE_LOCATION_UV, 2, offsetof(Vertex, uv)},
                      {shared::ENGINE_LOCATION_TANGENT, 4, offsetof(Vertex, tangent)},
                      {shared::ENGINE_LOCATION_COLOR, 4, offsetof(Vertex, color)},
                      {shared::ENGINE_LOCATION_UV1, 2, offsetof(Vertex, uv1)}};
    for (const auto& a : attributes) {
        glEnableVertexArrayAttrib(mVao.id(), GLuint(a.location));
        glVertexArrayAttribFormat(mVao.id(), GLuint(a.location), a.components, GL_FLOAT, GL_FALSE, GLuint(a.offset));
        glVertexArrayAttribBinding(mVao.id(), GLuint(a.location), 0);
    }
    mTextures.clear();
    for (const Texture& t : scene.textures) {
        const int levels = 1 + int(std::floor(std::log2(double(std::max(t.width, t.height)))));
        gl::Texture texture("texture '" + t.name + "'", t.srgb ? GL_SRGB8_ALPHA8 : GL_RGBA8, t.width, t.height, 0,
                            levels);
        glTextureSubImage2D(texture.id(), 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
        glGenerateTextureMipmap(texture.id());
        texture.setFilter(GLenum(t.minFilter), GLenum(t.magFilter));
        texture.setWrap(GLenum(t.wrapS), GLenum(t.wrapT));
        mTextures.push_back(std::move(texture));
    }
    if (mWhite.id() == 0) {
        mWhite = gl::Texture("white 1x1", GL_RGBA8, 1, 1);
        const unsigned char white[4] = {255, 255, 255, 255};
        glTextureSubImage2D(mWhite.id(), 0, 0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, white);
    }
}

void Renderer::ensureTargets(const RenderSettings& s) {
    // Point lights render six faces into 3 × 2 atlases; re-create the light's targets when that changes.
    const bool pointAtlas = mScene.light.type == LightKind::Point;
    if (pointAtlas != mPointAtlas) {
        mPointAtlas = pointAtlas;
        mShadowSize = 0;
        mRsmSize = 0;
    }
    if (s.size != mSize) {
        mSize = s.size;
        const int w = mSize.x, h = mSize.y;
        mNormal = gl::Texture("gbuffer normal+roughness", GL_RGBA32F, w, h);
        mBase = gl::Texture("gbuffer base+metallic", GL_RGBA16F, w, h);
        mEmissive = gl::Texture("gbuffer emissive+specular", GL_RGBA16F, w, h);
        mDepth = gl::Texture("gbuffer depth", GL_DEPTH_COMPONENT32F, w, h);
        mDirect = gl::Texture("direct radiance", GL_RGBA32F, w, h);
        mIrradiance = gl::Texture("indirect irradiance E", GL_RGBA32F, w, h);
        mSpecular = gl::Texture("indirect specular radiance L_s", GL_RGBA32F, w, h);
        mFinal = gl::Texture("final radiance", GL_RGBA32F, w, h);
        mIndirect = gl::Texture("indirect radiance", GL_RGBA32F, w, h);
        mDisplay = gl::Texture("display (tonemapped)", GL_RGBA8, w, h);
        mGbufferFbo = gl::Framebuffer("gbuffer", {mNormal.id(), mBase.id(), mEmissive.id()}, mDepth.id());
    }
    if (s.shadowSize != mShadowSize) {
        mShadowSize = s.shadowSize;
        ++mLightGeneration;
        const glm::ivec2 atlas = mPointAtlas ? glm::ivec2(3, 2) * (mShadowSize / 2) : glm::ivec2(mShadowSize);
        mShadow = gl::Texture("shadow map", GL_DEPTH_COMPONENT32F, atlas.x, atlas.y);
        mShadow.setFilter(GL_LINEAR, GL_LINEAR);
        glTextureParameteri(mShadow.id(), GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
        glTextureParameteri(mShadow.id(), GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
        mShadowFbo = gl::Framebuffer("shadow map", {}, mShadow.id());
    }
    if (s.rsmSize != mRsmSize) {
        mRsmSize = s.rsmSize;
        ++mLightGeneration;
        const glm::ivec2 r = mPointAtlas ? glm::ivec2(3, 2) * (mRsmSize / 2) : glm::ivec2(mRsmSize);
        mRsm.reset();  // the old targets go before the new ones are allocated
        mRsm = std::make_unique<slc::Rsm>(mGetProcAddress, r, "engine");
    }
}

void Renderer::setLightUniforms(const LightUniforms& u) {
    const Light& light = mScene.light;
    u.type.set(light.type == LightKind::Spot ? 0 : light.type == LightKind::Directional ? 1 : 2);
    u.position.set(light.position);
    u.direction.set(glm::normalize(light.direction));
    u.radiance.set(light.color * light.intensity);
    u.cone.set(glm::vec2(std::cos(light.outerAngle), std::cos(light.innerAngle)));
}

void Renderer::drawScene(const SurfaceShader& u, bool shadowCastersOnly) {
    glBindVertexArray(mVao.id());
    for (std::size_t i = 0; i < mDraws.size(); ++i) {
        const Draw& draw = mDraws[i];
        if (shadowCastersOnly && !mScene.meshes[i].castsShadow) continue;
        const Material& m = mScene.materials[std::size_t(draw.material)];
        // One-sided surfaces lose their back faces in every pass; meshes are counter-clockwise from the
        // front (the glTF loader turns the winding of mirroring nodes).
        if (m.doubleSided) {
            glDisable(GL_CULL_FACE);
        } else {
            glEnable(GL_CULL_FACE);
            glCullFace(GL_BACK);
            glFrontFace(GL_CCW);
        }
        u.baseColor.set(m.baseColor);
        u.baseAlpha.set(m.alpha);
        u.metallic.set(m.metallic);
        u.roughness.set(std::min(m.roughness * mSettings.roughnessScale, 1.0f));
        u.specular.set(m.specular);
        u.emissive.set(m.emissive);
        u.alphaCutoff.set(m.alphaMode == AlphaMode::Mask ? m.alphaCutoff : -1.0f);
        u.normalScale.set(m.normalTexture.scale);
        const TextureRef* refs[4] = {&m.baseColorTexture, &m.metallicRoughnessTexture, &m.normalTexture,
                                     &m.emissiveTexture};
        const int units[4] = {shared::ENGINE_UNIT_BASE_COLOR, shared::ENGINE_UNIT_METALLIC_ROUGHNESS,
                              shared::ENGINE_UNIT_NORMAL_MAP, shared::ENGINE_UNIT_EMISSIVE};
        glm::ivec4 has, uvSet;
        glm::vec4 linear[4];
        glm::vec2 offset[4];
        for (int i = 0; i < 4; ++i) {
            const int t = refs[i]->texture;
            has[i] = t >= 0 && std::size_t(t) < mTextures.size();
            glBindTextureUnit(GLuint(units[i]), has[i] ? mTextures[std::size_t(t)].id() : mWhite.id());
            linear[i] = glm::vec4(refs[i]->uvLinear[0], refs[i]->uvLinear[1]);
            offset[i] = refs[i]->uvOffset;
            uvSet[i] = refs[i]->texCoord;
        }
        u.hasTexture.set(has);
        u.uvLinear.set(linear, 4);
        u.uvOffset.set(offset, 4);
        u.uvSet.set(uvSet);
        glDrawElementsBaseVertex(GL_TRIANGLES, draw.indexCount, GL_UNSIGNED_INT,
                                 reinterpret_cast<const void*>(std::size_t(draw.firstIndex) * sizeof(std::uint32_t)),
                                 draw.baseVertex);
    }
    glDisable(GL_CULL_FACE);
}

int resolvedRsmSize(const RenderSettings& settings) {
    if (settings.rsmSize > 0) return settings.rsmSize;
    const std::int64_t sites = slc::resolveDefaults(settings.slc).vplSites;
    int size = kMinAutoRsmSize;
    while (std::int64_t(size) * size < sites) size *= 2;
    return size;
}

std::size_t frameBytesPerPixel(const RenderSettings& s) {
    constexpr std::size_t kTargets = 16 + 8 + 8 + 4 + 16 + 16 + 16 + 16 + 16 + 4;  // normal .. display
    return kTargets + slc::contextBytesPerPixel(s.slc);
}

void checkFrameSize(const RenderSettings& s) {
    GLint maxTexture = 0, maxWidth = 0, maxHeight = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTexture);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_WIDTH, &maxWidth);
    glGetIntegerv(GL_MAX_FRAMEBUFFER_HEIGHT, &maxHeight);
    const std::string size = std::to_string(s.size.x) + "x" + std::to_string(s.size.y);
    if (s.size.x > maxTexture || s.size.y > maxTexture)
        throw std::runtime_error("frame size " + size + " exceeds the context's GL_MAX_TEXTURE_SIZE of " +
                                 std::to_string(maxTexture));
    if (s.size.x > maxWidth || s.size.y > maxHeight)
        throw std::runtime_error("frame size " + size + " exceeds the context's GL_MAX_FRAMEBUFFER_WIDTH x HEIGHT of " +
                                 std::to_string(maxWidth) + "x" + std::to_string(maxHeight));
    const double bytes = double(s.size.x) * double(s.size.y) * double(frameBytesPerPixel(s));
    if (bytes > double(kFrameMemoryBudget))
        throw std::runtime_error("frame size " + size + " needs about " + std::to_string(int(bytes / double(1 << 20))) +
                                 " MiB of frame memory (" + std::to_string(frameBytesPerPixel(s)) +
                                 " B a pixel), more than the budget of " + std::to_string(kFrameMemoryBudget >> 20) +
                                 " MiB (engine::kFrameMemoryBudget)");
}

FrameTimes Renderer::render(const RenderSettings& requested) {
    if (requested.size.x <= 0 || requested.size.y <= 0) throw std::invalid_argument("render size must be positive");
    if (requested.size != mSize) checkFrameSize(requested);
    RenderSettings s = requested;
    s.rsmSize = resolvedRsmSize(requested);
    mSettings = s;
    ensureTargets(s);
    if (s.roughnessScale != mLightRoughnessScale) {  // the RSM holds roughness
        mLightRoughnessScale = s.roughnessScale;
        ++mLightGeneration;
    }
    FrameTimes times;
    gl::PassTimer& timer = *mTimer;
    timer.beginFrame();
    const Camera& camera = mScene.camera;
    mView = camera.view();
    mProj = camera.projection(float(s.size.x) / float(s.size.y));
    const glm::mat4 viewProj = mProj * mView;

    computeLightFaces();
    glDisable(GL_CULL_FACE);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    gbufferPass(s, viewProj);
    lightPasses(s, times);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT);
    directPass(s, viewProj);
    const glm::mat4 lastViewProj = mLastViewProj;
    mLastViewProj = viewProj;
    const std::vector<slc::PassTime> modulePasses =
        s.indirect ? indirectPass(s, lastViewProj) : std::vector<slc::PassTime>{};
    compositePass(s);
    tonemapPass(s);
    timer.endFrame();
    // With TimingClock::Query both the engine's and the module's times are the newest frame each has
    // resolved, without waiting (possibly not the same frame); with Finish they are this frame's.
    const std::vector<gl::TimedPass>& enginePasses = timer.latest();
    // Frame order: gbuffer, shadow, rsm, direct, (the module's passes), composite, tonemap.
    for (const gl::TimedPass& p : enginePasses) {
        times.passes.push_back({p.name, p.ms});
        if (p.name == "direct") times.passes.insert(times.passes.end(), modulePasses.begin(), modulePasses.end());
    }
    // Sub-entries ("cull_shade.assign") are already inside their parent pass.
    for (const slc::PassTime& p : times.passes)
        if (p.name.find('.') == std::string::npos) times.totalMs += p.ms;
    return times;
}

void Renderer::gbufferPass(const RenderSettings& s, const glm::mat4& viewProj) {
    gl::PassTimer::Scope pass(*mTimer, "gbuffer");
    const Camera& camera = mScene.camera;
    glBindFramebuffer(GL_FRAMEBUFFER, mGbufferFbo.id());
    glViewport(0, 0, s.size.x, s.size.y);
    const float zero[4] = {0, 0, 0, 0};
    for (int i = 0; i < 3; ++i) glClearNamedFramebufferfv(mGbufferFbo.id(), GL_COLOR, i, zero);
    glClearNamedFramebufferfi(mGbufferFbo.id(), GL_DEPTH_STENCIL, 0, shared::ENGINE_DEPTH_BACKGROUND, 0);
    // The camera's depth convention (engine_shared.glsl): reversed Z, zero to one, nearer is greater.
    glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
    glDepthFunc(GL_GREATER);
    const SurfaceShader& surface = typed(mTyped->surface, mShaders.program(gbufferProgram()));
    glUseProgram(surface.id);
    surface.viewProj.set(viewProj);
    surface.viewerPosition.set(camera.position);
    drawScene(surface, false);
    glClipControl(GL_LOWER_LEFT, GL_NEGATIVE_ONE_TO_ONE);
    glDepthFunc(GL_LESS);
}

// The light's passes (the shadow map, the RSM), each only when the light or the scene changed since it ran.
void Renderer::lightPasses(const RenderSettings& s, FrameTimes& times) {
    gl::PassTimer& timer = *mTimer;
    const Light& light = mScene.light;
    const glm::vec3 direction = glm::normalize(light.direction);
    const Bounds bounds = mScene.bounds();
    // The RSM's viewer, towards which its normals turn: the light, or a far point against the direction.
    const glm::vec3 lightEye = light.type == LightKind::Directional
                                   ? bounds.center() - direction * (2.0f * std::max(bounds.radius(), 1e-3f))
                                   : light.position;
    if (mShadowGeneration == mLightGeneration) {
        times.skippedPasses.push_back("shadow (reused)");
    } else {
        gl::PassTimer::Scope pass(timer, "shadow");
        glClearNamedFramebufferfi(mShadowFbo.id(), GL_DEPTH_STENCIL, 0, 1.0f, 0);
        const SurfaceShader& surface = typed(mTyped->surface, mShaders.program(shadowProgram()));
        glUseProgram(surface.id);
        renderFaces(surface, mShadowFbo.id(), glm::ivec2(mShadow.width(), mShadow.height()), false, lightEye);
        mShadowGeneration = mLightGeneration;
    }
    if (s.indirect && mRsmGeneration == mLightGeneration) {
        times.skippedPasses.push_back("rsm (reused)");
    } else if (s.indirect) {
        gl::PassTimer::Scope pass(timer, "rsm");
        mRsm->clear();
        const SurfaceShader& surface = typed(mTyped->surface, mShaders.program(rsmProgram()));
        glUseProgram(surface.id);
        setLightUniforms(surface.light);
        renderFaces(surface, mRsm->framebuffer(), mRsm->size(), true, lightEye);
        mRsmGeneration = mLightGeneration;
    }
}

void Renderer::directPass(const RenderSettings& s, const glm::mat4& viewProj) {
    gl::PassTimer::Scope pass(*mTimer, "direct");
    const Camera& camera = mScene.camera;
    const DirectShader& direct = typed(mTyped->direct, mShaders.program(directProgram()));
    glUseProgram(direct.id);
    glBindTextureUnit(shared::ENGINE_UNIT_GBUFFER_NORMAL, mNormal.id());
    glBindTextureUnit(shared::ENGINE_UNIT_GBUFFER_BASE, mBase.id());
    glBindTextureUnit(shared::ENGINE_UNIT_GBUFFER_EMISSIVE, mEmissive.id());
    glBindTextureUnit(shared::ENGINE_UNIT_GBUFFER_DEPTH, mDepth.id());
    glBindTextureUnit(shared::ENGINE_UNIT_SHADOW_MAP, mShadow.id());
    glBindImageTexture(shared::ENGINE_IMAGE_DIRECT, mDirect.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    direct.inverseViewProj.set(glm::inverse(viewProj));
    glm::mat4 faceViewProj[6];
    glm::vec4 faceRect[6];
    for (std::size_t f = 0; f < mFaces.size(); ++f) {
        faceViewProj[f] = mFaces[f].viewProj;
        faceRect[f] = mFaces[f].rect;
    }
    direct.faceViewProj.set(faceViewProj, GLsizei(mFaces.size()));
    direct.faceRect.set(faceRect, GLsizei(mFaces.size()));
    direct.faceCount.set(GLint(mFaces.size()));
    direct.cameraPosition.set(camera.position);
    direct.size.set(s.size);
    direct.shadowBias.set(2e-4f);
    setLightUniforms(direct.light);
    dispatchOver(s.size);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

// The module's indirect light into mIrradiance (and mSpecular), from the frame's G-buffer and RSM; returns
// its pass times.
std::vector<slc::PassTime> Renderer::indirectPass(const RenderSettings& s, const glm::mat4& lastViewProj) {
    const Light& light = mScene.light;
    const glm::vec3 direction = glm::normalize(light.direction);
    slc::FrameInputs in;
    in.gbuffer[0] = mNormal.id();
    in.gbuffer[1] = mBase.id();
    in.gbuffer[2] = mEmissive.id();
    in.depth = mDepth.id();
    in.view = mView;
    in.proj = mProj;
    in.size = s.size;
    mRsm->fill(in);
    in.rsmGeneration = mLightGeneration;
    // The module needs only where ω_i points: towards a position (spot, point) or against a direction.
    in.light.type = light.type == LightKind::Directional ? slc::LightType::Directional
                    : light.type == LightKind::Point     ? slc::LightType::Point
                                                         : slc::LightType::Spot;
    in.light.position = light.position;
    in.light.direction = direction;
    in.sceneVplKinds = mScene.vplKinds();
    in.frameIndex = s.frameIndex;
    in.previousViewProj = lastViewProj;
    if (s.slc.visibility != slc::Visibility::Off) {
        in.geometry = mGeometry;
        in.occlusion = mAlphaOcclusion.inputs();
    }
    mSlcInputs = in;
    mSlc->render(in, s.slc, mIrradiance.id(), s.slc.glossyReceivers ? mSpecular.id() : 0);
    return mSlc->passTimes();
}

void Renderer::compositePass(const RenderSettings& s) {
    gl::PassTimer::Scope pass(*mTimer, "composite");
    const CompositeShader& composite = typed(mTyped->composite, mShaders.program(compositeProgram()));
    glUseProgram(composite.id);
    glBindTextureUnit(shared::ENGINE_UNIT_COMPOSITE_DIRECT, mDirect.id());
    glBindTextureUnit(shared::ENGINE_UNIT_COMPOSITE_IRRADIANCE, mIrradiance.id());
    glBindTextureUnit(shared::ENGINE_UNIT_COMPOSITE_BASE, mBase.id());
    glBindTextureUnit(shared::ENGINE_UNIT_COMPOSITE_SPECULAR, mSpecular.id());
    glBindImageTexture(shared::ENGINE_IMAGE_FINAL, mFinal.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    glBindImageTexture(shared::ENGINE_IMAGE_INDIRECT, mIndirect.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA32F);
    composite.size.set(s.size);
    composite.indirectEnabled.set(s.indirect);
    composite.specularEnabled.set(s.slc.glossyReceivers);
    dispatchOver(s.size);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

void Renderer::tonemapPass(const RenderSettings& s) {
    gl::PassTimer::Scope pass(*mTimer, "tonemap");
    const TonemapShader& tonemap = typed(mTyped->tonemap, mShaders.program(tonemapProgram()));
    glUseProgram(tonemap.id);
    glBindTextureUnit(shared::ENGINE_UNIT_SOURCE, mFinal.id());
    glBindImageTexture(shared::ENGINE_IMAGE_DISPLAY, mDisplay.id(), 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    tonemap.size.set(s.size);
    tonemap.exposure.set(s.exposure);
    dispatchOver(s.size);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT |
                    GL_FRAMEBUFFER_BARRIER_BIT);
}

void Renderer::computeLightFaces() {
    const Light& light = mScene.light;
    const Bounds bounds = mScene.bounds();
    const float sceneRadius = std::max(bounds.radius(), 1e-3f);
    const glm::vec3 direction = glm::normalize(light.direction);
    auto upFor = [](const glm::vec3& d) { return std::abs(d.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0); };
    mFaces.clear();
    const float farDistance = glm::length(bounds.center() - light.position) + sceneRadius;
    const float nearDistance = std::max(farDistance * 1e-3f, 1e-3f);
    if (light.type == LightKind::Spot) {
        // A perspective frustum around the outer cone.
        const float halfFov = std::min(light.outerAngle * 1.05f + 0.01f, 1.45f);
        LightFace f;
        f.viewProj = glm::perspective(2.0f * halfFov, 1.0f, nearDistance, farDistance) *
                     glm::lookAt(light.position, light.position + direction, upFor(direction));
        f.axis = direction;
        mFaces.push_back(f);
        const float t = 2.0f * std::tan(halfFov) / float(mSettings.rsmSize);
        mFaceTexelArea = t * t;
    } else if (light.type == LightKind::Directional) {
        // An orthographic box around the scene's bounding sphere.
        const glm::vec3 eye = bounds.center() - direction * (2.0f * sceneRadius);
        LightFace f;
        f.viewProj = glm::ortho(-sceneRadius, sceneRadius, -sceneRadius, sceneRadius, 0.01f, 4.0f * sceneRadius) *
                     glm::lookAt(eye, bounds.center(), upFor(direction));
        f.axis = direction;
        mFaces.push_back(f);
        const float t = 2.0f * sceneRadius / float(mSettings.rsmSize);
        mFaceTexelArea = t * t;
    } else {
        // A cube: six 90° faces in a 3 × 2 atlas.
        const glm::vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
        for (int i = 0; i < 6; ++i) {
            LightFace f;
            f.axis = axes[i];
            f.viewProj = glm::perspective(glm::half_pi<float>(), 1.0f, nearDistance, farDistance) *
                         glm::lookAt(light.position, light.position + axes[i], upFor(axes[i]));
            f.rect = glm::vec4(float(i % 3) / 3.0f, float(i / 3) / 2.0f, 1.0f / 3.0f, 0.5f);
            mFaces.push_back(f);
        }
        const float t = 2.0f / float(mSettings.rsmSize / 2);
        mFaceTexelArea = t * t;
    }
}

void Renderer::renderFaces(const SurfaceShader& surface, GLuint fbo, glm::ivec2 atlas, bool rsm,
                           const glm::vec3& viewer) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    surface.viewerPosition.set(viewer);
    if (rsm) surface.rsmTexelArea.set(mFaceTexelArea);
    for (const LightFace& face : mFaces) {
        glViewport(GLint(face.rect.x * float(atlas.x)), GLint(face.rect.y * float(atlas.y)),
                   GLsizei(face.rect.z * float(atlas.x)), GLsizei(face.rect.w * float(atlas.y)));
        surface.viewProj.set(face.viewProj);
        if (rsm) surface.rsmFaceAxis.set(face.axis);
        drawScene(surface, true);
    }
}

void Renderer::renderView(GLuint source, int mode, int channel, float exposure, GLuint target) {
    const ViewShader& view = typed(mTyped->view, mShaders.program(viewProgram()));
    glUseProgram(view.id);
    glBindTextureUnit(shared::ENGINE_UNIT_SOURCE, source);
    glBindImageTexture(shared::ENGINE_IMAGE_DISPLAY, target, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RGBA8);
    view.size.set(mSize);
    view.mode.set(mode);
    view.channel.set(channel);
    view.exposure.set(exposure);
    dispatchOver(mSize);
    glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_FRAMEBUFFER_BARRIER_BIT | GL_TEXTURE_UPDATE_BARRIER_BIT);
}

ImageF Renderer::readRgb(GLuint texture, int width, int height) {
    std::vector<float> rgba(std::size_t(width) * std::size_t(height) * 4);
    glGetTextureImage(texture, 0, GL_RGBA, GL_FLOAT, GLsizei(rgba.size() * sizeof(float)), rgba.data());
    ImageF image;
    image.width = width;
    image.height = height;
    image.channels = 3;
    image.channelNames = {"R", "G", "B"};
    image.pixels.resize(std::size_t(width) * std::size_t(height) * 3);
    for (int y = 0; y < height; ++y)  // GL rows start at the bottom; images store the top row first
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 3; ++c)
                image.pixels[(std::size_t(y) * std::size_t(width) + std::size_t(x)) * 3 + std::size_t(c)] =
                    rgba[(std::size_t(height - 1 - y) * std::size_t(width) + std::size_t(x)) * 4 + std::size_t(c)];
    return image;
}

ImageF Renderer::readRadiance() { return readRgb(mFinal.id(), mSize.x, mSize.y); }
ImageF Renderer::readDirect() { return readRgb(mDirect.id(), mSize.x, mSize.y); }
ImageF Renderer::readIndirect() { return readRgb(mIndirect.id(), mSize.x, mSize.y); }
ImageF Renderer::readIrradiance() { return readRgb(mIrradiance.id(), mSize.x, mSize.y); }
ImageF Renderer::readSpecular() { return readRgb(mSpecular.id(), mSize.x, mSize.y); }

ImageF Renderer::readGbuffer() {
    const int w = mSize.x, h = mSize.y;
    const std::size_t n = std::size_t(w) * std::size_t(h);
    std::vector<float> normal(n * 4), base(n * 4), emissive(n * 4), depth(n);
    glGetTextureImage(mNormal.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(normal.size() * sizeof(float)), normal.data());
    glGetTextureImage(mBase.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(base.size() * sizeof(float)), base.data());
    glGetTextureImage(mEmissive.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(emissive.size() * sizeof(float)), emissive.data());
    glGetTextureImage(mDepth.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, GLsizei(depth.size() * sizeof(float)),
                      depth.data());
    ImageF image;
    image.width = w;
    image.height = h;
    image.channelNames = {"P.X",      "P.Y",       "P.Z",      "N.X",  "N.Y",  "N.Z",  "albedo.R", "albedo.G",
                          "albedo.B", "roughness", "metallic", "mask", "F0.R", "F0.G", "F0.B"};
    image.channels = int(image.channelNames.size());
    image.pixels.assign(n * std::size_t(image.channels), 0.0f);
    const glm::mat4 inverseViewProj = glm::inverse(mProj * mView);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const std::size_t src = std::size_t(h - 1 - y) * std::size_t(w) + std::size_t(x);
            float* out =
                &image.pixels[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * std::size_t(image.channels)];
            const float d = depth[src];
            if (d == shared::ENGINE_DEPTH_BACKGROUND) continue;  // background: all zero, mask 0
            const glm::vec2 ndc((float(x) + 0.5f) / float(w) * 2.0f - 1.0f,
                                (float(h - 1 - y) + 0.5f) / float(h) * 2.0f - 1.0f);
            const glm::vec4 world = inverseViewProj * glm::vec4(ndc, d, 1.0f);  // NDC z = depth (zero to one)
            const glm::vec3 p = glm::vec3(world) / world.w;
            // F0 as the module's decode makes it (slcF0: a receiver's lobe with glossy receivers).
            const glm::vec3 baseColor(base[src * 4], base[src * 4 + 1], base[src * 4 + 2]);
            const glm::vec3 f0 = slc::shared::slcF0(baseColor, base[src * 4 + 3], emissive[src * 4 + 3]);
            const float values[] = {
                p.x,         p.y,         p.z,         normal[src * 4],     normal[src * 4 + 1], normal[src * 4 + 2],
                baseColor.x, baseColor.y, baseColor.z, normal[src * 4 + 3], base[src * 4 + 3],   1.0f,
                f0.x,        f0.y,        f0.z};
            static_assert(sizeof(values) / sizeof(values[0]) == 15, "one value per channel name");
            std::copy(std::begin(values), std::end(values), out);
        }
    return image;
}

std::vector<unsigned char> Renderer::readDisplay() {
    const int w = mSize.x, h = mSize.y;
    std::vector<unsigned char> rgba(std::size_t(w) * std::size_t(h) * 4), out(rgba.size());
    glGetTextureImage(mDisplay.id(), 0, GL_RGBA, GL_UNSIGNED_BYTE, GLsizei(rgba.size()), rgba.data());
    const std::size_t row = std::size_t(w) * 4;
    for (int y = 0; y < h; ++y) std::copy_n(&rgba[std::size_t(h - 1 - y) * row], row, &out[std::size_t(y) * row]);
    return out;
}

}  // namespace engine
