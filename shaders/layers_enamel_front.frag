// The nearest enamel: its normal, the enamel-to-dentine map, the scan's colour or label and the
// tooth's chord along the inward normal, and the light through the tooth's own shape where it
// has been walked. Its position comes from depth.
#include "include/layers_surface.glsl"

in vec3 worldNormal;
in vec4 mapped;  // dentine position, enamel thickness
in vec4 surfaceColour;
in float chord;
in vec4 transportEnamel, transportDentine, transportFar;

uniform float toothIndex;

layout(location = 0) out vec4 outNormal;
layout(location = 1) out vec4 outMap;
layout(location = 2) out vec4 outColour;
layout(location = 3) out float outChord;
layout(location = 4) out vec4 outTransportEnamel;
layout(location = 5) out vec4 outTransportDentine;
layout(location = 6) out vec4 outTransportFar;

void main() {
    outNormal = layerNormal(worldNormal, toothIndex);
    outMap = mapped;
    outColour = surfaceColour;
    outChord = chord;
    outTransportEnamel = transportEnamel;
    outTransportDentine = transportDentine;
    outTransportFar = transportFar;
}
