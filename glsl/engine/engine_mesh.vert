// Shared vertex stage of the G-buffer, shadow-map and RSM passes: world-space vertices, one matrix.
layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

uniform mat4 viewProj;

out vec3 worldPosition;
out vec3 worldNormal;

void main() {
    worldPosition = inPosition;
    worldNormal = inNormal;
    gl_Position = viewProj * vec4(inPosition, 1.0);
}
