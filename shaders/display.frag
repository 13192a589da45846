// Scene-linear radiance -> display code values, over the background.
#include "include/colour.glsl"
#include "display_transform.glsl"

in vec2 uv;
out vec4 display;

layout(binding = 0) uniform sampler2D radiance;
uniform float exposureScale;
uniform bool transparentBackground;
uniform vec3 backgroundTop;
uniform vec3 backgroundBottom;
uniform bool toneMapping;
uniform float toneMapWhite;

void main() {
    vec4 value = texelFetch(radiance, ivec2(gl_FragCoord.xy), 0);
    float coverage = clamp(value.a, 0.0, 1.0);
    vec3 background = mix(backgroundBottom, backgroundTop, uv.y);
    // (e) Tone mapping of the teeth's radiance; the background is already a display colour.
    vec3 linear = value.rgb * exposureScale;
    if (toneMapping) linear = opalToneMap(linear, toneMapWhite);
    if (transparentBackground) {
        // Unpremultiplied colour with coverage as alpha, as PNG expects.
        display = vec4(opalDisplayTransform(linear), coverage);
    } else {
        vec3 composite = mix(background, linear, coverage);
        display = vec4(opalDisplayTransform(composite), 1.0);
    }
}
