// The equirectangular mapping of core/src/scene/Environment.cpp (Mitsuba's convention):
// u = atan(x, -z) / 2pi, v = acos(y) / pi; +Y up, the map's centre is +Z, a quarter of the width +X.
#ifndef OPAL_ENVIRONMENT_MAPPING_GLSL
#define OPAL_ENVIRONMENT_MAPPING_GLSL

const float OPAL_PI = 3.14159265358979;

vec2 opalDirectionToEquirect(vec3 d) {
    d = normalize(d);
    float u = atan(d.x, -d.z) / (2.0 * OPAL_PI);
    if (u < 0.0) u += 1.0;
    return vec2(u, acos(clamp(d.y, -1.0, 1.0)) / OPAL_PI);
}

vec3 opalEquirectToDirection(vec2 uv) {
    float phi = 2.0 * OPAL_PI * uv.x, theta = OPAL_PI * uv.y;
    return vec3(sin(phi) * sin(theta), cos(theta), -cos(phi) * sin(theta));
}

#endif
