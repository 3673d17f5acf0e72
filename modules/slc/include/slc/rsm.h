// slc::Rsm: the reflective shadow map in the module's standard layout, for a host that has none to reuse.
//
//   host RSM pass: bind framebuffer(), set the viewport to size(), render the scene from the light with a
//   fragment shader that includes "slc/slc_rsm_write.glsl" (installed under slc-glsl/) and calls
//   slcWriteRsm(...) ─► fill(FrameInputs&) ─► Context::render
//
//   texture(0) RGBA32F  xyz = world position, w = 1 (0 where clear(): no surface)
//   texture(1) RGBA16F  xyz = world normal (towards the light's side), w = perceptual roughness
//   texture(2) RGBA32F  rgb = flux Φ arriving at the texel (W; slcRsmTexelFlux), w = metallic
//   texture(3) RGBA16F  rgb = linear base colour, w = KHR_materials_specular factor
//   depth()    DEPTH_COMPONENT32F, for the pass's depth test
//
// A host with an RSM of its own in another layout reuses it instead: ContextDesc::rsmDecodeGlsl reads it.
// Point lights: any parametrization of the sphere whose texels each hold the flux arriving at their
// surface, e.g. the six 90° faces of a cube in a 3 × 2 atlas of one Rsm (the engine's), each face's flux with
// its own forward axis. Loader-neutral like slc.h: GL names are GlName.
#pragma once

#include <slc/slc.h>

#include <glm/glm.hpp>

#include <memory>

namespace slc {

class Rsm {
public:
    // Allocates the four targets and the depth buffer at `size` (immutable storage, GL_NEAREST, clamped)
    // and a complete framebuffer over them. Loads the module's GL through getProcAddress, like
    // Context::create. Throws std::runtime_error when size is not positive or beyond GL_MAX_TEXTURE_SIZE.
    Rsm(ProcLoader getProcAddress, glm::ivec2 size, const char* label = nullptr);
    // Deletes its textures and framebuffer: destroy it while its GL context is current, or call release()
    // first where that context is already gone.
    ~Rsm();
    // Forgets its GL names, as Context::release does: its destruction then makes no GL call (the names went
    // with the GL context). After it only destruction is allowed: the other members throw std::logic_error.
    void release();
    Rsm(const Rsm&) = delete;
    Rsm& operator=(const Rsm&) = delete;

    glm::ivec2 size() const;
    GlName framebuffer() const;  // colour attachments 0–3 = texture(0..3), draw buffers set, depth()
    GlName texture(int index) const;
    GlName depth() const;
    // Clears to "no surface" (all four targets 0) and depth 1, without touching any binding or state.
    void clear();
    // Sets FrameInputs::rsm and rsmSize to this map.
    void fill(FrameInputs& inputs) const;

private:
    struct Impl;
    const Impl& live(const char* member) const;  // throws std::logic_error after release()
    std::unique_ptr<Impl> mImpl;
};

// The texel area slcRsmTexelFlux needs, from the projection that renders an RSM (or one face of it) of
// `size` texels: for a perspective projection the texel's area on the image plane at distance 1, for an
// orthographic one its world area. Both are 4 / (proj[0][0]·proj[1][1]·width·height).
float rsmTexelArea(const glm::mat4& proj, glm::ivec2 size);

// The RSM writer (slc_rsm_write.glsl: slcRsmTexelFlux, slcWriteRsm and the four outputs) as GLSL text,
// for hosts whose shader loader has no #include: paste it into the RSM pass's fragment shader after the
// #version line. The same text the module embeds; it includes nothing.
const char* rsmWriteGlsl();

}  // namespace slc
