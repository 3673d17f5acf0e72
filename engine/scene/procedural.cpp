#include "scene/scene.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <stdexcept>

namespace engine {

const char* toString(LightKind kind) {
    switch (kind) {
        case LightKind::Spot:
            return "spot";
        case LightKind::Directional:
            return "directional";
        case LightKind::Point:
            return "point";
    }
    return "?";
}

glm::mat4 Camera::view() const { return glm::lookAt(position, target, up); }
// Reversed Z for GL_ZERO_TO_ONE (engine_shared.glsl's depth convention): glm's zero-to-one projection with
// the planes swapped maps znear to depth 1 and zfar to 0.
glm::mat4 Camera::projection(float aspect) const { return glm::perspectiveRH_ZO(yfov, aspect, zfar, znear); }

Bounds Scene::bounds() const {
    Bounds b;
    for (const Mesh& mesh : meshes)
        for (const Vertex& v : mesh.vertices) b.add(v.position);
    return b;
}

std::size_t Scene::triangleCount() const {
    std::size_t count = 0;
    for (const Mesh& mesh : meshes) count += mesh.indices.size() / 3;
    return count;
}

slc::VplKinds Scene::vplKinds() const {
    bool diffuse = false, glossy = false;
    for (const Mesh& mesh : meshes) {
        const Material& m = materials.at(std::size_t(mesh.material));
        glossy = glossy || m.specular > 0.0f || m.metallic > 0.0f;
        // A metallic-roughness texture can lower metallic below its factor: then ρ may be non-zero anywhere.
        const float leastMetallic = m.metallicRoughnessTexture.texture >= 0 ? 0.0f : m.metallic;
        const glm::vec3 rho = m.baseColor * (1.0f - leastMetallic);
        diffuse = diffuse || rho.x > 0.0f || rho.y > 0.0f || rho.z > 0.0f;
    }
    if (glossy && diffuse) return slc::VplKinds::All;
    return glossy ? slc::VplKinds::Glossy : slc::VplKinds::Diffuse;
}

Mesh makeQuad(const glm::vec3& corner, const glm::vec3& edgeU, const glm::vec3& edgeV, int material) {
    Mesh mesh;
    mesh.material = material;
    const glm::vec3 n = glm::normalize(glm::cross(edgeU, edgeV));
    mesh.vertices = {{corner, n, {0, 0}},
                     {corner + edgeU, n, {1, 0}},
                     {corner + edgeU + edgeV, n, {1, 1}},
                     {corner + edgeV, n, {0, 1}}};
    for (Vertex& v : mesh.vertices) v.tangent = glm::vec4(glm::normalize(edgeU), 1.0f);
    mesh.indices = {0, 1, 2, 0, 2, 3};
    return mesh;
}

namespace {
void append(Mesh& to, const Mesh& from) {
    const auto base = std::uint32_t(to.vertices.size());
    to.vertices.insert(to.vertices.end(), from.vertices.begin(), from.vertices.end());
    for (std::uint32_t i : from.indices) to.indices.push_back(base + i);
}
}  // namespace

Mesh makeBox(const glm::vec3& lo, const glm::vec3& hi, int material, bool inward) {
    Mesh box;
    box.material = material;
    const glm::vec3 d = hi - lo;
    const glm::vec3 x(d.x, 0, 0), y(0, d.y, 0), z(0, 0, d.z);
    // Outward faces, each wound counter-clockwise seen from outside.
    Mesh faces[6] = {makeQuad(lo, z, y, material), makeQuad(lo + x, y, z, material),
                     makeQuad(lo, x, z, material), makeQuad(lo + y, z, x, material),
                     makeQuad(lo, y, x, material), makeQuad(lo + z, x, y, material)};
    for (Mesh& face : faces) {
        if (inward) {
            for (Vertex& v : face.vertices) v.normal = -v.normal;
            for (std::size_t i = 0; i < face.indices.size(); i += 3)
                std::swap(face.indices[i + 1], face.indices[i + 2]);
        }
        append(box, face);
    }
    return box;
}

namespace {
void basis(const glm::vec3& axis, glm::vec3& u, glm::vec3& v) {
    const glm::vec3 a = glm::normalize(axis);
    u = glm::normalize(glm::cross(std::abs(a.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), a));
    v = glm::cross(a, u);
}
}  // namespace

Mesh makeTorus(const glm::vec3& center, const glm::vec3& axis, float majorRadius, float minorRadius, int material,
               int segments, int sides) {
    Mesh mesh;
    mesh.material = material;
    glm::vec3 u, v;
    basis(axis, u, v);
    const glm::vec3 a = glm::normalize(axis);
    const float tau = 6.28318530718f;
    for (int i = 0; i <= segments; ++i) {
        const float phi = tau * float(i) / float(segments);
        const glm::vec3 radial = std::cos(phi) * u + std::sin(phi) * v;
        for (int j = 0; j <= sides; ++j) {
            const float theta = tau * float(j) / float(sides);
            const glm::vec3 n = std::cos(theta) * radial + std::sin(theta) * a;
            mesh.vertices.push_back({center + majorRadius * radial + minorRadius * n,
                                     n,
                                     {float(i) / float(segments), float(j) / float(sides)}});
        }
    }
    const int row = sides + 1;
    for (int i = 0; i < segments; ++i)
        for (int j = 0; j < sides; ++j) {
            const auto p = std::uint32_t(i * row + j), q = std::uint32_t((i + 1) * row + j);
            mesh.indices.insert(mesh.indices.end(), {p, q, p + 1, p + 1, q, q + 1});
        }
    return mesh;
}

Mesh makeBand(const glm::vec3& base, float radius, float thickness, float height, int material, int segments) {
    Mesh mesh;
    mesh.material = material;
    const float tau = 6.28318530718f;
    const glm::vec3 up(0, 1, 0);
    auto ring = [&](float r, float y, const glm::vec3& normalSign, bool radialNormal) {
        for (int i = 0; i <= segments; ++i) {
            const float phi = tau * float(i) / float(segments);
            const glm::vec3 radial(std::cos(phi), 0.0f, std::sin(phi));
            const glm::vec3 n = radialNormal ? radial * normalSign.x : up;
            mesh.vertices.push_back({base + r * radial + y * up, n, {float(i) / float(segments), y}});
        }
    };
    const float inner = radius - thickness;
    // 0: outer bottom, 1: outer top (normals out); 2: inner bottom, 3: inner top (normals in); 4, 5: rim top.
    ring(radius, 0.0f, glm::vec3(1), true);
    ring(radius, height, glm::vec3(1), true);
    ring(inner, 0.0f, glm::vec3(-1), true);
    ring(inner, height, glm::vec3(-1), true);
    ring(radius, height, glm::vec3(1), false);
    ring(inner, height, glm::vec3(1), false);
    const auto row = std::uint32_t(segments + 1);
    auto strip = [&](std::uint32_t lower, std::uint32_t upper, bool flip) {
        for (std::uint32_t i = 0; i < std::uint32_t(segments); ++i) {
            const std::uint32_t a = lower * row + i, b = lower * row + i + 1, c = upper * row + i,
                                d = upper * row + i + 1;
            if (!flip) mesh.indices.insert(mesh.indices.end(), {a, c, b, b, c, d});
            else
                mesh.indices.insert(mesh.indices.end(), {a, b, c, b, d, c});
        }
    };
    strip(0, 1, false);
    strip(2, 3, true);
    strip(5, 4, false);
    return mesh;
}

std::vector<std::string> builtinSceneNames() { return {"room", "caustic", "diffuse"}; }

Camera frameCamera(const Bounds& bounds) {
    Camera c;
    const float r = std::max(bounds.radius(), 1e-3f);
    c.target = bounds.center();
    c.position = c.target + glm::vec3(0.0f, 0.35f, 1.0f) * (r * 2.2f);
    c.yfov = 0.8f;
    c.znear = r * 0.01f;
    c.zfar = r * 10.0f;
    return c;
}

Light frameLight(const Bounds& bounds) {
    Light l;
    const float r = std::max(bounds.radius(), 1e-3f);
    l.type = LightKind::Spot;
    l.position = bounds.center() + glm::vec3(0.6f, 1.6f, 1.2f) * r;
    l.direction = glm::normalize(bounds.center() - l.position);
    l.innerAngle = 0.6f;
    l.outerAngle = 0.8f;
    // About 3 W/m² at the scene's centre, whatever its scale.
    l.intensity = 3.0f * glm::dot(l.position - bounds.center(), l.position - bounds.center());
    return l;
}

void generateTangents(Mesh& mesh, int uvSet) {
    auto uvOf = [uvSet](const Vertex& v) { return uvSet == 1 ? v.uv1 : v.uv; };
    std::vector<glm::vec3> tangents(mesh.vertices.size(), glm::vec3(0.0f)),
        bitangents(mesh.vertices.size(), glm::vec3(0.0f));
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const std::uint32_t a = mesh.indices[i], b = mesh.indices[i + 1], c = mesh.indices[i + 2];
        const glm::vec3 e1 = mesh.vertices[b].position - mesh.vertices[a].position;
        const glm::vec3 e2 = mesh.vertices[c].position - mesh.vertices[a].position;
        const glm::vec2 d1 = uvOf(mesh.vertices[b]) - uvOf(mesh.vertices[a]),
                        d2 = uvOf(mesh.vertices[c]) - uvOf(mesh.vertices[a]);
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f) continue;
        const glm::vec3 t = (e1 * d2.y - e2 * d1.y) / det, bt = (e2 * d1.x - e1 * d2.x) / det;
        for (std::uint32_t v : {a, b, c}) {
            tangents[v] += t;
            bitangents[v] += bt;
        }
    }
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
        const glm::vec3 n = mesh.vertices[v].normal;
        glm::vec3 t = tangents[v] - n * glm::dot(n, tangents[v]);
        if (glm::dot(t, t) < 1e-20f) {  // no UV gradient: any vector across the normal
            t = glm::cross(std::abs(n.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0), n);
        }
        t = glm::normalize(t);
        // glTF's bitangent is cross(n, t)·w and points up the normal map's image, where its texture v runs
        // down: the sign follows −∂P/∂v, not ∂P/∂v (which turned every generated normal map's green around).
        const float sign = glm::dot(glm::cross(n, t), -bitangents[v]) < 0.0f ? -1.0f : 1.0f;
        mesh.vertices[v].tangent = glm::vec4(t, sign);
    }
}

Scene loadScene(const std::string& nameOrPath, const GltfOptions& options) {
    // The extension in any case (".Glb" too): the loader tells a GLB from its magic, not its name.
    auto endsWith = [&](const std::string& suffix) {
        if (nameOrPath.size() < suffix.size()) return false;
        for (std::size_t i = 0; i < suffix.size(); ++i)
            if (std::tolower(static_cast<unsigned char>(nameOrPath[nameOrPath.size() - suffix.size() + i])) !=
                suffix[i])
                return false;
        return true;
    };
    if (endsWith(".gltf") || endsWith(".glb")) return loadGltf(nameOrPath, options);
    return makeBuiltinScene(nameOrPath);
}

namespace {

// A closed 4 × 3 × 4 m room: red left wall, green right wall, white back, front and ceiling, a glossy
// GGX floor (α = 0.1) and a gold torus (α = 0.05) standing on it, lit by a spot light near the ceiling.
Scene makeRoom(bool allDiffuse) {
    Scene s;
    s.name = allDiffuse ? "diffuse" : "room";
    auto material = [&](const char* name, glm::vec3 base, float metallic, float roughness, float specular) {
        Material m;
        m.name = name;
        m.baseColor = base;
        m.metallic = allDiffuse ? 0.0f : metallic;
        m.roughness = allDiffuse ? 1.0f : roughness;
        m.specular = allDiffuse ? 0.0f : specular;
        s.materials.push_back(m);
        return int(s.materials.size() - 1);
    };
    const int white = material("white wall", {0.73f, 0.73f, 0.73f}, 0.0f, 1.0f, 0.0f);
    const int red = material("red wall", {0.63f, 0.065f, 0.05f}, 0.0f, 1.0f, 0.0f);
    const int green = material("green wall", {0.14f, 0.45f, 0.091f}, 0.0f, 1.0f, 0.0f);
    const int floor = material("glossy floor", {0.45f, 0.42f, 0.40f}, 0.0f, std::sqrt(0.1f), 1.0f);
    const int gold = material("gold torus", {1.0f, 0.78f, 0.34f}, 1.0f, std::sqrt(0.05f), 1.0f);

    const float w = 2.0f, h = 3.0f;
    s.meshes.push_back(makeQuad({-w, 0, w}, {2 * w, 0, 0}, {0, 0, -2 * w}, floor));  // floor, normal +y
    s.meshes.push_back(makeQuad({-w, h, -w}, {2 * w, 0, 0}, {0, 0, 2 * w}, white));  // ceiling, -y
    s.meshes.push_back(makeQuad({-w, 0, -w}, {2 * w, 0, 0}, {0, h, 0}, white));      // back, +z
    s.meshes.push_back(makeQuad({w, 0, w}, {-2 * w, 0, 0}, {0, h, 0}, white));       // front, -z
    s.meshes.push_back(makeQuad({-w, 0, w}, {0, 0, -2 * w}, {0, h, 0}, red));        // left, +x
    s.meshes.push_back(makeQuad({w, 0, -w}, {0, 0, 2 * w}, {0, h, 0}, green));       // right, -x
    s.meshes.push_back(makeTorus({0.2f, 0.62f, -0.6f}, {0.0f, 0.0f, 1.0f}, 0.5f, 0.12f, gold));

    s.light.type = LightKind::Spot;
    s.light.position = {-0.9f, 2.85f, 1.2f};
    s.light.direction = glm::normalize(glm::vec3(0.2f, 0.0f, -0.6f) - s.light.position);
    s.light.color = {1.0f, 0.93f, 0.82f};
    s.light.intensity = 30.0f;
    s.light.innerAngle = 0.55f;
    s.light.outerAngle = 0.8f;

    s.camera.position = {0.0f, 1.45f, 1.95f};
    s.camera.target = {0.0f, 0.9f, -1.0f};
    s.camera.yfov = 1.05f;
    s.camera.znear = 0.02f;
    s.camera.zfar = 20.0f;
    return s;
}

// A gold band (ring, α = 0.02) on a large diffuse floor, lit from the side: the inside of the ring focuses
// the light into a glossy caustic (a cardioid) on the floor inside and beside it.
Scene makeCaustic() {
    Scene s;
    s.name = "caustic";
    Material floor, ring;
    floor.name = "diffuse floor";
    floor.baseColor = {0.8f, 0.8f, 0.8f};
    floor.specular = 0.0f;
    ring.name = "gold ring";
    ring.baseColor = {1.0f, 0.86f, 0.57f};
    ring.metallic = 1.0f;
    ring.roughness = std::sqrt(0.02f);
    s.materials = {floor, ring};
    const float e = 4.0f;
    s.meshes.push_back(makeQuad({-e, 0, e}, {2 * e, 0, 0}, {0, 0, -2 * e}, 0));
    s.meshes.push_back(makeBand({0.0f, 0.0f, 0.0f}, 1.0f, 0.04f, 0.35f, 1));

    s.light.type = LightKind::Spot;
    s.light.position = {-3.2f, 1.6f, 0.0f};
    s.light.direction = glm::normalize(glm::vec3(0.3f, 0.1f, 0.0f) - s.light.position);
    s.light.color = {1.0f, 0.95f, 0.88f};
    s.light.intensity = 40.0f;
    s.light.innerAngle = 0.35f;
    s.light.outerAngle = 0.5f;

    s.camera.position = {1.2f, 3.4f, 2.6f};
    s.camera.target = {0.1f, 0.0f, 0.0f};
    s.camera.yfov = 0.85f;
    s.camera.znear = 0.05f;
    s.camera.zfar = 30.0f;
    return s;
}

}  // namespace

Scene makeBuiltinScene(const std::string& name) {
    if (name == "room") return makeRoom(false);
    if (name == "diffuse") return makeRoom(true);
    if (name == "caustic") return makeCaustic();
    throw std::invalid_argument("unknown built-in scene '" + name + "' (built-in: room, caustic, diffuse)");
}

}  // namespace engine
