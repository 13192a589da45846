// The enamel surface, carrying each vertex's dentine position and enamel thickness (eq. 5), and
// the tooth's chord along its inward normal.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;  // the scan's own colour, or its label (GpuScene)
layout(location = 3) in vec3 dentinePosition;
layout(location = 4) in float enamelThickness;
layout(location = 5) in float inwardChord;  // mm: how deep the tooth is behind the vertex (layers/InwardChord.h)

uniform mat4 viewProjection;

out vec3 worldNormal;
out vec4 mapped;  // dentine position, enamel thickness
out vec4 surfaceColour;
out float chord;

void main() {
    worldNormal = normal;
    mapped = vec4(dentinePosition, enamelThickness);
    surfaceColour = colour;
    chord = inwardChord;
    gl_Position = viewProjection * vec4(position, 1.0);
}
