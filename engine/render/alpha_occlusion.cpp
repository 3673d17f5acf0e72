#include "render/alpha_occlusion.h"

#include <glm/glm.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace engine {

namespace {

// The wrap codes of the layout (alpha_occlusion.h) for a glTF sampler's GL wrap mode.
float wrapCode(int wrap) {
    constexpr int kMirroredRepeat = 0x8370, kClampToEdge = 0x812F;
    return wrap == kMirroredRepeat ? 1.0f : wrap == kClampToEdge ? 2.0f : 0.0f;
}

// `t`'s alpha resampled bilinearly (texel centres, clamped at the edges) to size × size.
std::vector<unsigned char> resampledAlpha(const Texture& t, int size) {
    std::vector<unsigned char> out(std::size_t(size) * std::size_t(size));
    auto alpha = [&](int x, int y) {
        x = std::clamp(x, 0, t.width - 1);
        y = std::clamp(y, 0, t.height - 1);
        return float(t.rgba[(std::size_t(y) * std::size_t(t.width) + std::size_t(x)) * 4 + 3]);
    };
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            const float u = (float(x) + 0.5f) * float(t.width) / float(size) - 0.5f;
            const float v = (float(y) + 0.5f) * float(t.height) / float(size) - 0.5f;
            const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
            const float fu = u - float(x0), fv = v - float(y0);
            const float a = (alpha(x0, y0) * (1 - fu) + alpha(x0 + 1, y0) * fu) * (1 - fv) +
                            (alpha(x0, y0 + 1) * (1 - fu) + alpha(x0 + 1, y0 + 1) * fu) * fv;
            out[std::size_t(y) * std::size_t(size) + std::size_t(x)] = (unsigned char)std::lround(a);
        }
    return out;
}

bool masked(const Scene& scene, const Mesh& mesh) {
    return mesh.material >= 0 && std::size_t(mesh.material) < scene.materials.size() &&
           scene.materials[std::size_t(mesh.material)].alphaMode == AlphaMode::Mask;
}

}  // namespace

void AlphaOcclusion::build(const Scene& scene, const std::vector<int>& meshes, std::vector<std::string>& log) {
    // Which materials and textures the masked meshes use: their texels and layers.
    std::map<int, int> materialTexel, textureLayer;
    std::size_t records = 0;
    for (int m : meshes) {
        const Mesh& mesh = scene.meshes[std::size_t(m)];
        if (!masked(scene, mesh)) continue;
        materialTexel.emplace(mesh.material, 0);
        const int t = scene.materials[std::size_t(mesh.material)].baseColorTexture.texture;
        if (t >= 0 && std::size_t(t) < scene.textures.size()) textureLayer.emplace(t, 0);
        records += mesh.indices.size() / 3;
    }
    const std::size_t base = 1 + (materialTexel.empty() ? 0 : meshes.size());
    const std::size_t texels = base + 3 * materialTexel.size() + 3 * records;
    GLint most = 0;
    glGetIntegerv(GL_MAX_TEXTURE_BUFFER_SIZE, &most);
    std::vector<glm::vec4> data(1, glm::vec4(0.0f));
    mMaskedTriangles = 0;
    bool layered = false;
    if (!materialTexel.empty() && texels > std::size_t(most)) {
        log.push_back("alpha masks: " + std::to_string(records) + " masked triangles need " + std::to_string(texels) +
                      " texels, past this driver's buffer texture size of " + std::to_string(most) +
                      ": shadow rays treat them as opaque");
    } else if (!materialTexel.empty()) {
        data.resize(texels, glm::vec4(0.0f));
        data[0] = {float(meshes.size()), float(materialTexel.size()), 0.0f, 0.0f};
        int layers = 0;
        for (auto& entry : textureLayer) entry.second = layers++;
        std::size_t next = base;
        for (auto& entry : materialTexel) {
            const Material& material = scene.materials[std::size_t(entry.first)];
            const TextureRef& ref = material.baseColorTexture;
            const auto layer = textureLayer.find(ref.texture);
            const Texture* texture = layer == textureLayer.end() ? nullptr : &scene.textures[std::size_t(ref.texture)];
            entry.second = int(next);
            data[next++] = {layer == textureLayer.end() ? -1.0f : float(layer->second), material.alphaCutoff,
                            material.alpha,
                            texture ? wrapCode(texture->wrapS) + 4.0f * wrapCode(texture->wrapT) : 0.0f};
            data[next++] = glm::vec4(ref.uvLinear[0], ref.uvLinear[1]);
            data[next++] = glm::vec4(ref.uvOffset, 0.0f, 0.0f);
        }
        std::uint32_t primitive = 0, record = 0;
        for (std::size_t i = 0; i < meshes.size(); ++i) {
            const Mesh& mesh = scene.meshes[std::size_t(meshes[i])];
            const bool mask = masked(scene, mesh);
            data[1 + i] = {float(primitive), mask ? float(record) : -1.0f,
                           mask ? float(materialTexel[mesh.material]) : 0.0f, 0.0f};
            primitive += std::uint32_t(mesh.indices.size() / 3);
            if (!mask) continue;
            const bool second = scene.materials[std::size_t(mesh.material)].baseColorTexture.texCoord == 1;
            for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3, ++record) {
                const Vertex* v[3] = {&mesh.vertices[mesh.indices[t]], &mesh.vertices[mesh.indices[t + 1]],
                                      &mesh.vertices[mesh.indices[t + 2]]};
                auto uv = [&](int k) { return second ? v[k]->uv1 : v[k]->uv; };
                glm::vec4* r = &data[base + 3 * materialTexel.size() + 3 * std::size_t(record)];
                r[0] = glm::vec4(uv(0), uv(1));
                r[1] = glm::vec4(uv(2), v[0]->color.a, v[1]->color.a);
                r[2] = glm::vec4(v[2]->color.a, 0.0f, 0.0f, 0.0f);
            }
        }
        mMaskedTriangles = int(record);
        // A layer per masked base colour texture, at the largest of their sizes (at most kMaxMaskLayerSize).
        int size = 1;
        for (const auto& entry : textureLayer) {
            const Texture& t = scene.textures[std::size_t(entry.first)];
            size = std::max({size, std::min(t.width, kMaxMaskLayerSize), std::min(t.height, kMaxMaskLayerSize)});
        }
        if (!textureLayer.empty()) {
            layered = true;
            mMasks = gl::Texture("alpha masks", GL_R8, size, size, int(textureLayer.size()));
            for (const auto& entry : textureLayer) {
                const std::vector<unsigned char> alpha = resampledAlpha(scene.textures[std::size_t(entry.first)], size);
                glTextureSubImage3D(mMasks.id(), 0, 0, 0, entry.second, size, size, 1, GL_RED, GL_UNSIGNED_BYTE,
                                    alpha.data());
            }
        }
    }
    if (!layered) mMasks = gl::Texture("alpha masks (none)", GL_R8, 1, 1, 1);  // never sampled
    // The hook wraps the coordinates itself (per material); the layer is sampled inside [0, 1].
    mMasks.setFilter(GL_LINEAR, GL_LINEAR);
    mMasks.setWrap(GL_CLAMP_TO_EDGE, GL_CLAMP_TO_EDGE);
    mData = gl::Buffer("alpha mask data", data.size() * sizeof(glm::vec4), data.data(), 0);
    mDataTexture = gl::BufferTexture("alpha mask data", GL_RGBA32F, mData);
}

}  // namespace engine
