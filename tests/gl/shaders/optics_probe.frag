// Evaluates one function of include/optics.glsl per pixel, for comparison with its CPU twin.
// x = (column + 0.5) / width and y = (row + 0.5) / height are the function's inputs.
#include "include/optics.glsl"
#include "include/plain_surface.glsl"

out vec4 result;
uniform int probe;
uniform vec2 size;
uniform vec3 sigmaA, sigmaS;
uniform float g;

void main() {
    float x = gl_FragCoord.x / size.x, y = gl_FragCoord.y / size.y;
    vec3 value = vec3(0.0);
    if (probe == 0) value = vec3(opalFresnel(x, 1.0, 1.0 + y));
    else if (probe == 1) value = vec3(opalFresnel(x, 1.0 + y, 1.0));
    else if (probe == 2) value = vec3(opalHenyeyGreenstein(2.0 * x - 1.0, 0.98 * y));
    else if (probe == 3) value = opalOutwardSingleScattering(0.9, 0.8, sigmaA, sigmaS, g, 3.0 * y, x, 0.3 + 0.7 * y, -0.4);
    else if (probe == 4) value = opalInwardSingleScattering(0.9, 0.8, sigmaA, sigmaS, g, 0.5 + y, x, 0.25 + 0.75 * y, 0.6);
    else if (probe == 5 || probe == 6) {
        vec3 r, t;
        opalKubelkaMunk(sigmaA * (0.2 + 2.0 * x), sigmaS, g, 0.05 + 3.0 * y, r, t);
        value = probe == 5 ? r : t;
    }
    else if (probe == 7) value = vec3(opalRefractedCosine(x, 1.0 + 0.7 * y, 1.63));
    else if (probe == 8) value = vec3(opalHenyeyGreensteinForwardFraction(0.98 * x));
    else if (probe == 9) value = vec3(opalRoughTransmittance(x, 1.33, 1.63, 1.0 + y));
    else if (probe == 10) value = opalPlainSurfaceRadiance(vec3(0.52, 0.17, 0.17), 1.3 + 0.3 * y, y, x, vec3(0.8, 0.6, 0.4), vec3(2.0, 1.5, 1.0));
    result = vec4(value, 1.0);
}
