// The nearest enamel: its normal and the enamel-to-dentine map. Its position comes from depth.
#include "include/layers_surface.glsl"

in vec3 worldNormal;
in vec4 mapped;  // dentine position, enamel thickness

uniform float toothIndex;

layout(location = 0) out vec4 outNormal;
layout(location = 1) out vec4 outMap;

void main() {
    outNormal = layerNormal(worldNormal, toothIndex);
    outMap = mapped;
}
