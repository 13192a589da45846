// Image-based lighting of the enamel surface: a smooth dielectric coat (exact Fresnel at the
// enamel's index of refraction) over a diffuse body lit by the irradiance of the environment.
// This is the stand-in shading that runs the pipeline end to end; the layered model of the
// paper replaces it with its own passes.
#include "include/environment.glsl"
#include "include/fresnel.glsl"

in vec2 uv;
out vec4 radiance;

layout(binding = 0) uniform sampler2D frontPosition;
layout(binding = 1) uniform sampler2D frontNormal;
uniform vec3 eye;
uniform float enamelEta;
uniform vec3 bodyAlbedo;
uniform float glossLod;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(frontPosition, pixel, 0);
    if (position.w <= 0.0) {
        radiance = vec4(0.0);
        return;
    }
    vec3 n = normalize(texelFetch(frontNormal, pixel, 0).xyz);
    vec3 toEye = normalize(eye - position.xyz);
    float cosView = max(dot(n, toEye), 0.0);
    float reflectance = opalFresnelDielectric(cosView, enamelEta);
    vec3 reflected = opalEnvironment(reflect(-toEye, n), glossLod);
    vec3 body = bodyAlbedo * opalIrradiance(n);
    radiance = vec4(reflectance * reflected + (1.0 - reflectance) * body, 1.0);
}
