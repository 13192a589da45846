// Enamel surface into the G-buffer: positions and normals in scan coordinates (mm).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;

uniform mat4 viewProjection;

out vec3 worldPosition;
out vec3 worldNormal;
out vec4 vertexColour;

void main() {
    worldPosition = position;
    worldNormal = normal;
    vertexColour = colour;
    gl_Position = viewProjection * vec4(position, 1.0);
}
