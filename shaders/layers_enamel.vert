// The enamel surface, carrying each vertex's dentine position and enamel thickness (eq. 5), and
// the tooth's chord along its inward normal.
layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec4 colour;  // the scan's own colour, or its label (GpuScene)
layout(location = 3) in vec3 dentinePosition;
layout(location = 4) in float enamelThickness;
layout(location = 5) in float inwardChord;  // mm: how deep the tooth is behind the vertex (layers/InwardChord.h)
// The light through the tooth's own shape, per part (render/ToothTransport.h, vertexLight; w 0:
// not walked), the slope of the whole light over the direction it leaves in, and the sky the
// vertex sees.
layout(location = 6) in vec4 enamelLight;
layout(location = 7) in vec4 dentineLight;
layout(location = 8) in vec4 farLight;
layout(location = 9) in vec4 lightSlope;  // one for the three parts
layout(location = 10) in vec4 skyCone;  // axis, openness (layers/SkyCone.h)

uniform mat4 viewProjection;
uniform vec3 eye;

out vec3 worldNormal;
out vec4 mapped;  // dentine position, enamel thickness
out vec4 surfaceColour;
out float chord;
out vec4 transportEnamel, transportDentine, transportFar, sky;

void main() {
    worldNormal = normal;
    mapped = vec4(dentinePosition, enamelThickness);
    surfaceColour = colour;
    chord = inwardChord;
    // Turned towards the eye, per vertex: the light changes over a tooth, not over a triangle.
    float towards = max(0.0, 1.0 + dot(lightSlope.xyz, normalize(eye - position)));
    transportEnamel = vec4(enamelLight.rgb * towards, enamelLight.w);
    transportDentine = vec4(dentineLight.rgb * towards, dentineLight.w);
    transportFar = vec4(farLight.rgb * towards, farLight.w);
    sky = skyCone;
    gl_Position = viewProjection * vec4(position, 1.0);
}
