// One surface into the layer targets: position (w = coverage), normal (w = tooth index), and
// for the enamel front the enamel-to-dentine map. Draws that bind fewer targets drop the rest.
in vec3 worldPosition;
in vec3 worldNormal;
in vec4 mapped;

uniform float toothIndex;

layout(location = 0) out vec4 outPosition;
layout(location = 1) out vec4 outNormal;
layout(location = 2) out vec4 outMap;

void main() {
    // The normal as the scan's winding gives it (outward). Crown shells are open at the margin,
    // and where their inside shows the normal is turned to face the viewer.
    vec3 n = normalize(worldNormal);
    outPosition = vec4(worldPosition, 1.0);
    outNormal = vec4(gl_FrontFacing ? n : -n, toothIndex);
    outMap = mapped;
}
