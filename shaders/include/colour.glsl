// Colour helpers shared by passes.
#ifndef OPAL_COLOUR_GLSL
#define OPAL_COLOUR_GLSL

float opalLuminance(vec3 linearRec709) { return dot(linearRec709, vec3(0.2126, 0.7152, 0.0722)); }

// The sRGB transfer function (IEC 61966-2-1), for values in [0,1].
vec3 opalSrgbEncode(vec3 linear) {
    vec3 c = clamp(linear, 0.0, 1.0);
    return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

// Its inverse: sRGB code values in [0,1] to linear.
vec3 opalSrgbDecode(vec3 encoded) {
    vec3 c = clamp(encoded, 0.0, 1.0);
    return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}

// Extended Reinhard on luminance (core/include/opal/render/ToneMap.h).
vec3 opalToneMap(vec3 c, float white) {
    float luminance = opalLuminance(c);
    if (luminance <= 0.0) return vec3(0.0);
    float mapped = luminance * (1.0 + luminance / (white * white)) / (1.0 + luminance);
    return c * (mapped / luminance);
}

#endif
