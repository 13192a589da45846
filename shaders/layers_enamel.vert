// The enamel surface, carrying each vertex's dentine position and enamel thickness (eq. 5).
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;  // the scan's own colour, or its label (GpuScene)
layout(location = 3) in vec3 dentinePosition;
layout(location = 4) in float enamelThickness;

uniform mat4 viewProjection;

out vec3 worldNormal;
out vec4 mapped;  // dentine position, enamel thickness
out vec4 surfaceColour;

void main() {
    worldNormal = normal;
    mapped = vec4(dentinePosition, enamelThickness);
    surfaceColour = colour;
    gl_Position = viewProjection * vec4(position, 1.0);
}
