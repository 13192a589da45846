// The dentine surface.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

uniform mat4 viewProjection;

out vec3 worldPosition;
out vec3 worldNormal;
out vec4 mapped;

void main() {
    worldPosition = position;
    worldNormal = normal;
    mapped = vec4(position, 0.0);
    gl_Position = viewProjection * vec4(position, 1.0);
}
