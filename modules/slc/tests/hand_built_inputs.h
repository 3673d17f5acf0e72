// Hand-built module inputs for the module's GL tests: G-buffers of planes and RSMs of chosen texels, so
// every expected value can be computed in the test from first principles.
//
// Default set-up: view = proj = identity, so NDC is world space, and the G-buffer is the plane z = 0
// (window depth 0.5) facing +z. Tests may set their own camera (mView, mProj) and depth per pixel.
#pragma once

#include "gl_test.h"
#include "technique.h"

#include <glkit/shader.h>

#include <glm/gtc/matrix_transform.hpp>
#include <slc/slc.h>

#include <functional>
#include <memory>
#include <random>
#include <string>
#include <vector>

namespace slctest {

inline const char* kDecode = R"(
SlcSurface slcDecodeSurface(ivec2 pixel) {
    SlcSurface s = slcDefaultSurface();
    float depth = texelFetch(slcDepth, pixel, 0).r;
    s.valid = depth < 1.0;
    s.position = slcReconstructPosition(pixel, depth);
    s.normal = normalize(texelFetch(slcGbuffer0, pixel, 0).xyz);
    return s;
}
)";

// The module's shaders as Context::create assembles them, with this file's surface decode and the standard
// RSM decode: for tests that build module programs themselves.
inline slc::ShaderLibrary moduleLibrary() {
    slc::ShaderLibrary library(slc::moduleShaderSources());
    library.add("slc/host_surface_decode.glsl", kDecode);
    library.add("slc/host_rsm_decode.glsl", slc::kStandardRsmDecodeGlsl);
    return library;
}

struct RsmTexel {
    glm::vec3 position, normal, flux, base;
    float roughness, metallic, specular;
};

// `count` RSM texels above the plane z = 0 facing it: random positions (z in [0.2, 1.2]), normals, fluxes
// and base colours, every roughness, 30 % metals and 20 % without a specular lobe.
inline std::vector<RsmTexel> randomRsmTexels(unsigned seed, int count) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);
    std::vector<RsmTexel> texels;
    for (int i = 0; i < count; ++i) {
        RsmTexel t;
        t.position = {unit(rng) * 2 - 1, unit(rng) * 2 - 1, 0.2f + unit(rng)};
        t.normal = glm::normalize(glm::vec3(unit(rng) - 0.5f, unit(rng) - 0.5f, -1.0f));
        t.flux = {unit(rng), unit(rng), unit(rng)};
        t.base = {unit(rng), unit(rng), unit(rng)};
        t.roughness = unit(rng);
        t.metallic = unit(rng) < 0.3f ? 1.0f : 0.0f;
        t.specular = unit(rng) < 0.2f ? 0.0f : 1.0f;
        texels.push_back(t);
    }
    return texels;
}

class HandBuiltGLTest : public GLTest {
protected:
    void SetUp() override {
        GLTest::SetUp();
        slc::ContextDesc desc;
        desc.getProcAddress = context().procAddress();
        desc.surfaceDecodeGlsl = kDecode;
        desc.timing = slc::TimingClock::Finish;
        desc.label = "slc test";
        mSlc = slc::Context::create(desc);
    }
    void TearDown() override {
        mSlc.reset();
        GLTest::TearDown();
    }

    void makePlane(int size) {
        makeGbuffer(size, [](int, int) { return 0.5f; });
    }
    // A G-buffer of planes facing +z: `windowDepth(x, y)` per pixel (GL rows, bottom first; 1 = background);
    // `normalAt(x, y)`, where given, the pixel's normal instead of +z.
    void makeGbuffer(int size, const std::function<float(int, int)>& windowDepth,
                     const std::function<glm::vec3(int, int)>& normalAt = nullptr) {
        mSize = size;
        mNormal = slc::gl::Texture("test gbuffer normal", GL_RGBA32F, size, size);
        mDepth = slc::gl::Texture("test depth", GL_R32F, size, size);
        mOut = slc::gl::Texture("test irradiance", GL_RGBA32F, size, size);
        std::vector<float> normal(std::size_t(size * size) * 4);
        mDepthValues.assign(std::size_t(size * size), 0.0f);
        for (std::size_t i = 0; i < normal.size(); i += 4) {
            const int x = int(i / 4) % size, y = int(i / 4) / size;
            const glm::vec3 n = normalAt ? normalAt(x, y) : glm::vec3(0.0f, 0.0f, 1.0f);
            normal[i] = n.x, normal[i + 1] = n.y, normal[i + 2] = n.z;
        }
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) mDepthValues[std::size_t(y * size + x)] = windowDepth(x, y);
        glTextureSubImage2D(mNormal.id(), 0, 0, 0, size, size, GL_RGBA, GL_FLOAT, normal.data());
        glTextureSubImage2D(mDepth.id(), 0, 0, 0, size, size, GL_RED, GL_FLOAT, mDepthValues.data());
    }
    // A camera at z = 4 looking down −z at the origin (0.9 rad vertical field of view, near 0.5, far 20).
    void lookDownZ() {
        mView = glm::lookAt(glm::vec3(0, 0, 4), glm::vec3(0, 0, 0), glm::vec3(0, 1, 0));
        mProj = glm::perspective(0.9f, 1.0f, 0.5f, 20.0f);
    }
    // Window depth of the view-space depth d (> 0) under mProj.
    float windowDepthOf(float d) const {
        const glm::vec4 clip = mProj * glm::vec4(0.0f, 0.0f, -d, 1.0f);
        return clip.z / clip.w * 0.5f + 0.5f;
    }
    // World position of pixel (x, y) reconstructed from the stored depth, as slcReconstructPosition does.
    glm::vec3 reconstruct(int x, int y) const {
        const glm::vec2 ndc = (glm::vec2(x, y) + 0.5f) / float(mSize) * 2.0f - 1.0f;
        const glm::vec4 world =
            glm::inverse(mProj * mView) * glm::vec4(ndc, mDepthValues[std::size_t(y * mSize + x)] * 2.0f - 1.0f, 1.0f);
        return glm::vec3(world) / world.w;
    }

    void makeRsm(int size, const std::vector<RsmTexel>& texels) {
        mRsmSize = size;
        std::vector<float> planes[4];
        for (auto& p : planes) p.reserve(texels.size() * 4);
        for (const RsmTexel& t : texels) {
            planes[0].insert(planes[0].end(), {t.position.x, t.position.y, t.position.z, 1.0f});
            planes[1].insert(planes[1].end(), {t.normal.x, t.normal.y, t.normal.z, t.roughness});
            planes[2].insert(planes[2].end(), {t.flux.x, t.flux.y, t.flux.z, t.metallic});
            planes[3].insert(planes[3].end(), {t.base.x, t.base.y, t.base.z, t.specular});
        }
        for (int i = 0; i < 4; ++i) {
            mRsm[i] = slc::gl::Texture("test rsm " + std::to_string(i), GL_RGBA32F, size, size);
            glTextureSubImage2D(mRsm[i].id(), 0, 0, 0, size, size, GL_RGBA, GL_FLOAT, planes[i].data());
        }
    }

    // A size × size RSM of one texel repeated: a grey diffuse surface at (0, 0, 0.5) facing the plane, lit
    // with flux 1 (the set-up of tests that need VPLs, not particular ones).
    void makeGreyRsm(int size) {
        const RsmTexel t{{0, 0, 0.5f}, {0, 0, -1}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}, 1.0f, 0.0f, 0.0f};
        makeRsm(size, std::vector<RsmTexel>(std::size_t(size * size), t));
    }

    slc::FrameInputs inputs(glm::vec3 lightDirection) const {
        slc::FrameInputs in;
        in.gbuffer[0] = mNormal.id();
        in.depth = mDepth.id();
        in.view = mView;
        in.proj = mProj;
        in.size = {mSize, mSize};
        for (int i = 0; i < 4; ++i) in.rsm[i] = mRsm[i].id();
        in.rsmSize = {mRsmSize, mRsmSize};
        in.light.type = slc::LightType::Directional;
        in.light.direction = glm::normalize(lightDirection);
        return in;
    }

    std::vector<glm::vec4> readOut() const {  // GL rows, bottom first
        std::vector<glm::vec4> out(std::size_t(mSize * mSize));
        glGetTextureImage(mOut.id(), 0, GL_RGBA, GL_FLOAT, GLsizei(out.size() * sizeof(glm::vec4)), out.data());
        return out;
    }
    // World position of pixel (x, y) in the set-up above (GL rows, bottom first).
    glm::vec3 pixelPosition(int x, int y) const {
        return {(float(x) + 0.5f) / float(mSize) * 2.0f - 1.0f, (float(y) + 0.5f) / float(mSize) * 2.0f - 1.0f, 0.0f};
    }

    std::unique_ptr<slc::Context> mSlc;
    glm::mat4 mView{1.0f}, mProj{1.0f};
    std::vector<float> mDepthValues;
    int mSize = 0, mRsmSize = 0;
    slc::gl::Texture mNormal, mDepth, mOut, mRsm[4];
};


}  // namespace slctest
