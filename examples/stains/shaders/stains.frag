// Extrinsic stain in the pellicle (StainOptics.h has the model and its CPU reference): modifies
// "radiance", attenuating what comes from beneath the film and leaving the saliva's reflection.
#include "include/colour.glsl"
#include "stains_optics.glsl"

out vec4 stained;

layout(binding = 0) uniform sampler2D radiance;
layout(binding = 1) uniform sampler2D salivaReflection;
layout(binding = 2) uniform sampler2D enamelReflection;
layout(binding = 3) uniform sampler2D frontPosition;
layout(binding = 4) uniform sampler2D frontNormal;  // w: the tooth's index
layout(binding = 5) uniform sampler2D enamelMap;    // w: enamel thickness t of eq. 5

const int maxTeeth = 64;
uniform vec2 toothThicknessRange[maxTeeth];  // t_min, t_max of each tooth
uniform vec3 eye;
uniform vec3 opticalDepth;  // at full stain
uniform float severity;
uniform float marginHeight;
uniform float cervicalBand;
uniform float overall;
uniform float patchiness;
uniform float patchSizeMm;
uniform bool salivaTerm;
uniform bool enamelReflectionTerm;

// Value noise in [0, 1] on a lattice of unit spacing: stains come in patches.
float hash(vec3 p) { return fract(sin(dot(p, vec3(127.1, 311.7, 74.7))) * 43758.5453); }
float valueNoise(vec3 p) {
    vec3 i = floor(p), f = fract(p);
    vec3 u = f * f * (3.0 - 2.0 * f);
    float x00 = mix(hash(i), hash(i + vec3(1, 0, 0)), u.x);
    float x10 = mix(hash(i + vec3(0, 1, 0)), hash(i + vec3(1, 1, 0)), u.x);
    float x01 = mix(hash(i + vec3(0, 0, 1)), hash(i + vec3(1, 0, 1)), u.x);
    float x11 = mix(hash(i + vec3(0, 1, 1)), hash(i + vec3(1, 1, 1)), u.x);
    return mix(mix(x00, x10, u.y), mix(x01, x11, u.y), u.z);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 value = texelFetch(radiance, pixel, 0);
    vec4 normal = texelFetch(frontNormal, pixel, 0);
    if (value.a <= 0.0 || dot(normal.xyz, normal.xyz) == 0.0) {
        stained = value;  // background
        return;
    }
    vec3 position = texelFetch(frontPosition, pixel, 0).xyz;
    int tooth = clamp(int(normal.w + 0.5), 0, maxTeeth - 1);
    vec2 range = toothThicknessRange[tooth];
    float t = texelFetch(enamelMap, pixel, 0).w;
    float height = range.y > range.x ? clamp((t - range.x) / (range.y - range.x), 0.0, 1.0) : 1.0;

    float amount = opalStainAmount(height, marginHeight, cervicalBand, overall);
    float patches = smoothstep(0.3, 0.7, valueNoise(position / patchSizeMm));
    amount *= severity * mix(1.0, patches, patchiness);

    vec3 n = normalize(normal.xyz);
    float mu = abs(dot(n, normalize(eye - position)));
    vec3 saliva = salivaTerm ? texelFetch(salivaReflection, pixel, 0).rgb : vec3(0.0);
    vec3 enamel = enamelReflectionTerm ? texelFetch(enamelReflection, pixel, 0).rgb : vec3(0.0);
    stained = vec4(opalStainedRadiance(value.rgb, saliva, enamel, amount * opticalDepth, mu), value.a);
}
