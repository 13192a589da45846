// Prefiltering, step 1: the irradiance map. Each texel of a small equirectangular map holds
// E(n) / pi = (1/pi) * integral of L(w) max(0, n.w) dw, summed over every texel of a low mip
// level of the radiance map (weighted by its solid angle). Smooth, so 64x32 texels carry it.
#include "include/environment_mapping.glsl"

in vec2 uv;
out vec4 irradiance;

layout(binding = 0) uniform sampler2D radiance;
uniform int sourceLevel;

void main() {
    // Texture row 0 is the map's top row (+Y), in the map and in this output alike.
    vec3 n = opalEquirectToDirection(uv);
    ivec2 size = textureSize(radiance, sourceLevel);
    vec3 sum = vec3(0.0);
    float dPhiDTheta = (2.0 * OPAL_PI / float(size.x)) * (OPAL_PI / float(size.y));
    for (int y = 0; y < size.y; ++y) {
        float v = (float(y) + 0.5) / float(size.y);
        float sinTheta = sin(OPAL_PI * v);
        for (int x = 0; x < size.x; ++x) {
            vec3 w = opalEquirectToDirection(vec2((float(x) + 0.5) / float(size.x), v));
            float cosine = dot(n, w);
            if (cosine <= 0.0) continue;
            vec3 l = texelFetch(radiance, ivec2(x, y), sourceLevel).rgb;
            sum += l * cosine * sinTheta;
        }
    }
    irradiance = vec4(sum * dPhiDTheta / OPAL_PI, 1.0);
}
