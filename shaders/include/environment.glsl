// Environment lookups. The mapping is the one of core/src/scene/Environment.cpp (Mitsuba's
// convention): u = atan(x, -z) / 2pi, v = acos(y) / pi, +Y up, the map's centre is +Z.
#ifndef OPAL_ENVIRONMENT_GLSL
#define OPAL_ENVIRONMENT_GLSL

const float OPAL_PI = 3.14159265358979;

layout(binding = 8) uniform sampler2D opalEnvironmentRadiance;
uniform int opalEnvironmentMipLevels;
uniform float opalEnvironmentRotation;  // radians about +Y
uniform vec3 opalIrradianceSH[9];        // see IrradianceSH in core/include/opal/scene/Environment.h

// The direction in the map's frame: turning the map by +angle about +Y turns the lookup by -angle.
vec3 opalToEnvironmentFrame(vec3 d) {
    float c = cos(opalEnvironmentRotation), s = sin(opalEnvironmentRotation);
    return vec3(c * d.x - s * d.z, d.y, s * d.x + c * d.z);
}

vec2 opalDirectionToEquirect(vec3 d) {
    d = normalize(d);
    float u = atan(d.x, -d.z) / (2.0 * OPAL_PI);
    if (u < 0.0) u += 1.0;
    return vec2(u, acos(clamp(d.y, -1.0, 1.0)) / OPAL_PI);
}

// Radiance from a direction, blurred to the mip level that a lobe of the given width covers.
vec3 opalEnvironment(vec3 direction, float lod) {
    vec2 uv = opalDirectionToEquirect(opalToEnvironmentFrame(direction));
    // Row 0 of the texture is the top of the map (+Y): flip v into GL's bottom-up convention.
    return textureLod(opalEnvironmentRadiance, vec2(uv.x, 1.0 - uv.y), lod).rgb;
}

// Irradiance / pi for a surface with normal n: the radiance of a white Lambertian surface.
vec3 opalIrradiance(vec3 n) {
    n = normalize(opalToEnvironmentFrame(n));
    vec3 e = opalIrradianceSH[0] * 0.282095
           + opalIrradianceSH[1] * (0.488603 * n.y) + opalIrradianceSH[2] * (0.488603 * n.z)
           + opalIrradianceSH[3] * (0.488603 * n.x)
           + opalIrradianceSH[4] * (1.092548 * n.x * n.y) + opalIrradianceSH[5] * (1.092548 * n.y * n.z)
           + opalIrradianceSH[6] * (0.315392 * (3.0 * n.z * n.z - 1.0))
           + opalIrradianceSH[7] * (1.092548 * n.x * n.z)
           + opalIrradianceSH[8] * (0.546274 * (n.x * n.x - n.y * n.y));
    return max(e, vec3(0.0));
}

#endif
