// The layers seen one at a time, for checking a setup: the enamel's thickness along the view
// (colour-mapped), plain shading of the enamel surface, one term of the shading model, or the
// wall thickness behind the surface (colour-mapped, red under the minimum). Reads
// the textures of the frame just rendered; writes display code values.
#include "include/colour.glsl"
#include "include/colour_map.glsl"

out vec4 display;

layout(binding = 0) uniform sampler2D enamelFront;   // xyz position, w coverage
layout(binding = 1) uniform sampler2D dentineFront;
layout(binding = 2) uniform sampler2D thickness;     // r through the tooth, g through the dentine
layout(binding = 3) uniform sampler2D enamelNormal;
layout(binding = 4) uniform sampler2D term;          // scene-linear radiance of one term
layout(binding = 5) uniform sampler2D surfaceColour; // the scan's colours or labels (sRGB code values)
layout(binding = 6) uniform sampler2D wall;          // r: the chord along the inward normal (mm)

uniform int mode;          // 1 enamel thickness, 2 plain shading, 3 a term, 4 colours and labels, 5 wall thickness
uniform float rangeMm;     // the thickness at the top of the colour scale
uniform float wallMinimumMm;  // mode 5: thinner walls are red
uniform float exposureScale;
uniform float toneMapWhite;
uniform vec3 eye;
uniform vec3 background;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 front = texelFetch(enamelFront, pixel, 0);
    if (front.w < 0.5) {
        display = vec4(background, 1.0);
        return;
    }
    if (mode == 1) {
        // Along the view: from the enamel's surface to the dentine's, or through the whole
        // tooth where the ray meets no dentine (the all-enamel edges).
        vec4 dentine = texelFetch(dentineFront, pixel, 0);
        float enamel = dentine.w >= 0.5 ? distance(front.xyz, dentine.xyz) : texelFetch(thickness, pixel, 0).r;
        display = vec4(opalViridis(enamel / rangeMm), 1.0);
    } else if (mode == 5) {
        // Interpolated between the vertices' chords, as the shading reads them.
        float chord = texelFetch(wall, pixel, 0).r;
        display = vec4(chord < wallMinimumMm ? vec3(0.86, 0.08, 0.06) : opalViridis(chord / rangeMm), 1.0);
    } else if (mode == 2 || mode == 4) {
        vec3 n = normalize(texelFetch(enamelNormal, pixel, 0).xyz);
        float lambert = abs(dot(n, normalize(eye - front.xyz)));
        // Colours and labels: the surface's own colour (decoded to linear), shaded the same way.
        vec3 albedo = mode == 4 ? opalSrgbDecode(texelFetch(surfaceColour, pixel, 0).rgb) : vec3(1.0);
        display = vec4(opalSrgbEncode(albedo * (0.08 + 0.72 * lambert)), 1.0);
    } else {
        vec3 linear = texelFetch(term, pixel, 0).rgb * exposureScale;
        display = vec4(opalSrgbEncode(opalToneMap(linear, toneMapWhite)), 1.0);
    }
}
