// Prefiltering, step 2: glossy levels. Level k holds the radiance map convolved with a
// normalised Phong lobe of exponent `exponent` around each direction, by filtered importance
// sampling (Krivanek and Colbert 2008): lobe-distributed directions, each read from the mip level
// whose texels are as large as the solid angle the sample stands for.
#include "include/environment_mapping.glsl"

in vec2 uv;
out vec4 filtered;

layout(binding = 0) uniform sampler2D radiance;
uniform float exponent;
uniform int samples;

vec2 hammersley(int i, int n) {
    uint bits = uint(i);
    bits = (bits << 16u) | (bits >> 16u);
    bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
    bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
    bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
    bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
    return vec2((float(i) + 0.5) / float(n), float(bits) * 2.3283064365386963e-10);
}

void main() {
    // Texture row 0 is the map's top row (+Y), in the map and in this output alike.
    vec3 r = opalEquirectToDirection(uv);
    vec3 t = normalize(cross(r, abs(r.y) < 0.99 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 b = cross(r, t);
    ivec2 size = textureSize(radiance, 0);
    float texelSolidAngle = (2.0 * OPAL_PI / float(size.x)) * (OPAL_PI / float(size.y));
    float maxLevel = float(textureQueryLevels(radiance) - 1);
    vec3 sum = vec3(0.0);
    for (int i = 0; i < samples; ++i) {
        vec2 xi = hammersley(i, samples);
        // cos(theta) distributed as (n + 1) cos^n: pdf = (n + 1) / 2pi cos^n.
        float cosTheta = pow(1.0 - xi.x, 1.0 / (exponent + 1.0));
        float sinTheta = sqrt(max(0.0, 1.0 - cosTheta * cosTheta));
        float phi = 2.0 * OPAL_PI * xi.y;
        vec3 w = cosTheta * r + sinTheta * (cos(phi) * t + sin(phi) * b);
        float pdf = (exponent + 1.0) / (2.0 * OPAL_PI) * pow(cosTheta, exponent);
        float sampleSolidAngle = 1.0 / (float(samples) * pdf);
        // Equirectangular texels shrink towards the poles by sin(theta).
        float sinPolar = max(sqrt(max(0.0, 1.0 - w.y * w.y)), 1e-3);
        float level = clamp(0.5 * log2(sampleSolidAngle / (texelSolidAngle * sinPolar)) + 1.0, 0.0, maxLevel);
        sum += textureLod(radiance, opalDirectionToEquirect(w), level).rgb;
    }
    filtered = vec4(sum / float(samples), 1.0);
}
