// Fragment stage of the raster passes, one file with three permutations:
//   (none)          G-buffer: 0 = normal + roughness, 1 = base colour + metallic, 2 = emissive + specular
//   ENGINE_RSM      reflective shadow map: 0 = position + 1, 1 = normal + roughness, 2 = flux + metallic,
//                   3 = base colour + specular (the layout slc::FrameInputs::rsm documents)
//   ENGINE_DEPTH    shadow map: depth only
// Surfaces are two-sided: the normal is turned towards the viewer (the camera, or the light for the RSM).
#include "engine/engine_light.glsl"

in vec3 worldPosition;
in vec3 worldNormal;

uniform vec3 viewerPosition;      // camera or light position; for directional lights a far point
uniform vec3 baseColor;
uniform float metallic;
uniform float roughness;
uniform float specular;
uniform vec3 emissive;

#if defined(ENGINE_DEPTH)
void main() {}
#elif defined(ENGINE_RSM)
uniform float rsmTexelArea;   // spot: texel area on the plane at distance 1; directional: world area
layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outFlux;
layout(location = 3) out vec4 outBase;
void main() {
    vec3 n = normalize(worldNormal);
    if (dot(n, engineTowardsLight(worldPosition)) < 0.0) n = -n;
    outPosition = vec4(worldPosition, 1.0);
    outNormal = vec4(n, roughness);
    outFlux = vec4(engineTexelFlux(worldPosition, rsmTexelArea), metallic);
    outBase = vec4(baseColor, specular);
}
#else
layout(location = 0) out vec4 outNormal;
layout(location = 1) out vec4 outBase;
layout(location = 2) out vec4 outEmissive;
void main() {
    vec3 n = normalize(worldNormal);
    if (dot(n, viewerPosition - worldPosition) < 0.0) n = -n;
    outNormal = vec4(n, roughness);
    outBase = vec4(baseColor, metallic);
    outEmissive = vec4(emissive, specular);
}
#endif
