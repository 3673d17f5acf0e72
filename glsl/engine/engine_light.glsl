// The scene light (engine::Light): spot with a smooth cone, directional, or point.
#ifndef ENGINE_LIGHT_GLSL
#define ENGINE_LIGHT_GLSL

const int ENGINE_LIGHT_SPOT = 0;
const int ENGINE_LIGHT_DIRECTIONAL = 1;
const int ENGINE_LIGHT_POINT = 2;

uniform int lightType;
uniform vec3 lightPosition;
uniform vec3 lightDirection;    // unit, the way the light shines
uniform vec3 lightRadiance;     // colour × intensity: W/sr (spot, point) or W/m² (directional)
uniform vec2 lightCone;         // cos(outer), cos(inner)

vec3 engineTowardsLight(vec3 x) {
    return lightType == ENGINE_LIGHT_DIRECTIONAL ? -lightDirection : normalize(lightPosition - x);
}

float engineSpotFactor(vec3 x) {
    if (lightType != ENGINE_LIGHT_SPOT) return 1.0;
    float c = dot(normalize(x - lightPosition), lightDirection);
    return smoothstep(lightCone.x, lightCone.y, c);
}

// Irradiance on a plane facing the light at x (before the receiver's cosine).
vec3 engineLightIrradiance(vec3 x) {
    if (lightType == ENGINE_LIGHT_DIRECTIONAL) return lightRadiance;
    vec3 d = lightPosition - x;
    return lightRadiance * engineSpotFactor(x) / dot(d, d);
}

#endif
