// The nearest enamel: its normal, the enamel-to-dentine map, the scan's colour or label and the
// tooth's chord along the inward normal. Its position comes from depth.
#include "include/layers_surface.glsl"

in vec3 worldNormal;
in vec4 mapped;  // dentine position, enamel thickness
in vec4 surfaceColour;
in float chord;

uniform float toothIndex;

layout(location = 0) out vec4 outNormal;
layout(location = 1) out vec4 outMap;
layout(location = 2) out vec4 outColour;
layout(location = 3) out float outChord;

void main() {
    outNormal = layerNormal(worldNormal, toothIndex);
    outMap = mapped;
    outColour = surfaceColour;
    outChord = chord;
}
