// The nearest enamel: its normal, the enamel-to-dentine map, the scan's colour or label and the
// tooth's chord along the inward normal, and the light through the tooth's own shape where it
// has been walked, with the sky each point sees. Its position comes from depth.
#include "include/layers_surface.glsl"
#include "include/sky_cone.glsl"

in vec3 worldNormal;
in vec4 mapped;  // dentine position, enamel thickness
in vec4 surfaceColour;
in float chord;
in vec4 transportEnamel, transportDentine, transportFar, sky;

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
    // The cone in the w channels (include/sky_cone.glsl).
    bool walked = transportEnamel.w > 0.5;
    vec2 axis = opalOctahedral(length(sky.xyz) > 1e-6 ? sky.xyz : worldNormal);
    outTransportEnamel = vec4(transportEnamel.rgb, walked ? 1.0 + clamp(sky.w, 0.0, 1.0) : 0.0);
    outTransportDentine = vec4(transportDentine.rgb, axis.x);
    outTransportFar = vec4(transportFar.rgb, axis.y);
}
