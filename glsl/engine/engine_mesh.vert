// Shared vertex stage of the G-buffer, shadow-map and RSM passes: world-space vertices, one matrix.
#include "engine/engine_shared.glsl"
layout(location = ENGINE_LOCATION_POSITION) in vec3 inPosition;
layout(location = ENGINE_LOCATION_NORMAL) in vec3 inNormal;
layout(location = ENGINE_LOCATION_UV) in vec2 inUv;
layout(location = ENGINE_LOCATION_TANGENT) in vec4 inTangent;
layout(location = ENGINE_LOCATION_COLOR) in vec4 inColor;
layout(location = ENGINE_LOCATION_UV1) in vec2 inUv1;

uniform mat4 viewProj;

out vec3 worldPosition;
out vec3 worldNormal;
out vec2 uv;
out vec2 uv1;
out vec4 worldTangent;
out vec4 vertexColor;

void main() {
    worldPosition = inPosition;
    worldNormal = inNormal;
    uv = inUv;
    uv1 = inUv1;
    worldTangent = inTangent;
    vertexColor = inColor;
    gl_Position = viewProj * vec4(inPosition, 1.0);
}
