// A farthest surface: its normal only. Its position comes from depth.
#include "include/layers_surface.glsl"

in vec3 worldNormal;

uniform float toothIndex;

layout(location = 0) out vec4 outNormal;

void main() {
    outNormal = layerNormal(worldNormal, toothIndex);
}
