// The enamel surface, carrying each vertex's dentine position and enamel thickness (eq. 5), and
// the tooth's chord along its inward normal.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;  // the scan's own colour, or its label (GpuScene)
layout(location = 3) in vec3 dentinePosition;
layout(location = 4) in float enamelThickness;
layout(location = 5) in float inwardChord;  // mm: how deep the tooth is behind the vertex (layers/InwardChord.h)
// The light through the tooth's own shape, per part (render/ToothTransport.h; w 0: not walked).
layout(location = 6) in vec4 enamelLight;
layout(location = 7) in vec4 dentineLight;
layout(location = 8) in vec4 farLight;

uniform mat4 viewProjection;

out vec3 worldNormal;
out vec4 mapped;  // dentine position, enamel thickness
out vec4 surfaceColour;
out float chord;
out vec4 transportEnamel, transportDentine, transportFar;

void main() {
    worldNormal = normal;
    mapped = vec4(dentinePosition, enamelThickness);
    surfaceColour = colour;
    chord = inwardChord;
    transportEnamel = enamelLight;
    transportDentine = dentineLight;
    transportFar = farLight;
    gl_Position = viewProjection * vec4(position, 1.0);
}
