// The scene light (engine::Light): spot with a smooth cone, or directional.
#ifndef ENGINE_LIGHT_GLSL
#define ENGINE_LIGHT_GLSL

uniform int lightType;          // 0 spot, 1 directional
uniform vec3 lightPosition;
uniform vec3 lightDirection;    // unit, the way the light shines
uniform vec3 lightRadiance;     // colour × intensity: W/sr (spot) or W/m² (directional)
uniform vec2 lightCone;         // cos(outer), cos(inner)

vec3 engineTowardsLight(vec3 x) {
    return lightType == 0 ? normalize(lightPosition - x) : -lightDirection;
}

float engineSpotFactor(vec3 x) {
    if (lightType != 0) return 1.0;
    float c = dot(normalize(x - lightPosition), lightDirection);
    return smoothstep(lightCone.x, lightCone.y, c);
}

// Irradiance on a plane facing the light at x (before the receiver's cosine).
vec3 engineLightIrradiance(vec3 x) {
    if (lightType != 0) return lightRadiance;
    vec3 d = lightPosition - x;
    return lightRadiance * engineSpotFactor(x) / dot(d, d);
}

// Flux through one RSM texel: spot: I·spot·(texel area at distance 1)·cos³ of the angle off the axis (the
// texel's solid angle); directional: E·(texel world area).
vec3 engineTexelFlux(vec3 x, float texelArea) {
    if (lightType != 0) return lightRadiance * texelArea;
    float c = dot(normalize(x - lightPosition), lightDirection);
    return lightRadiance * engineSpotFactor(x) * texelArea * c * c * c;
}
#endif
