// The GPU twins of core/optics: the same formulas, in float, tested against the CPU versions
// (tests/gl/ShaderOpticsTest.cpp). Names follow the paper.
#ifndef OPAL_OPTICS_GLSL
#define OPAL_OPTICS_GLSL

#include "include/fresnel.glsl"

const float OPAL_OPTICS_PI = 3.14159265358979;

// The cosine on the far side of an interface (0 at total internal reflection).
float opalRefractedCosine(float cosI, float etaI, float etaT) {
    float ratio = etaI / etaT;
    float sin2T = ratio * ratio * max(0.0, 1.0 - cosI * cosI);
    return sin2T >= 1.0 ? 0.0 : sqrt(1.0 - sin2T);
}

// Unpolarised reflectance from etaI into etaT (core/optics/Fresnel.h).
float opalFresnel(float cosI, float etaI, float etaT) { return opalFresnelDielectric(cosI, etaT / etaI); }

// Section 2.5: R^exponent, and 1 - R^exponent.
float opalRoughTransmittance(float cosI, float etaI, float etaT, float exponent) {
    return 1.0 - pow(opalFresnel(cosI, etaI, etaT), exponent);
}

float opalHenyeyGreenstein(float cosTheta, float g) {
    float d = 1.0 + g * g - 2.0 * g * cosTheta;
    return (1.0 - g * g) / (4.0 * OPAL_OPTICS_PI * d * sqrt(d));
}

// The forward share of scattering (core/optics/PhaseFunction.h).
float opalHenyeyGreensteinForwardFraction(float g) {
    if (abs(g) < 1e-6) return 0.5;
    return (1.0 - g * g) / (2.0 * g) * (1.0 / (1.0 - g) - 1.0 / sqrt(1.0 + g * g));
}

// Eq. 1.
vec3 opalReducedIntensity(float transmittanceIn, float transmittanceOut, vec3 tau, float mu0) {
    return mu0 <= 0.0 ? vec3(0.0) : transmittanceIn * transmittanceOut * exp(-tau / mu0);
}

// Eq. 2, and eq. 4 where mu = mu0.
vec3 opalInwardSingleScattering(float transmittanceIn, float transmittanceOut, vec3 sigmaA, vec3 sigmaS, float g,
                                float thickness, float mu0, float mu, float cosScatter) {
    if (mu0 <= 0.0 || mu <= 0.0) return vec3(0.0);
    vec3 sigmaT = sigmaA + sigmaS;
    vec3 tau = sigmaT * thickness;
    vec3 factor = transmittanceIn * transmittanceOut * (sigmaS / sigmaT) * opalHenyeyGreenstein(cosScatter, g);
    if (abs(mu0 - mu) <= 1e-4 * mu) return factor * (tau / mu) * exp(-tau / mu);
    return factor * mu0 / (mu0 - mu) * (exp(-tau / mu0) - exp(-tau / mu));
}

// Eq. 3.
vec3 opalOutwardSingleScattering(float transmittanceIn, float transmittanceOut, vec3 sigmaA, vec3 sigmaS, float g,
                                 float thickness, float mu0, float mu, float cosScatter) {
    if (mu0 <= 0.0 || mu <= 0.0) return vec3(0.0);
    vec3 sigmaT = sigmaA + sigmaS;
    vec3 tau = sigmaT * thickness;
    return transmittanceIn * transmittanceOut * (sigmaS / sigmaT) * opalHenyeyGreenstein(cosScatter, g) * mu0 /
           (mu0 + mu) * (1.0 - exp(-tau * (1.0 / mu0 + 1.0 / mu)));
}

// Kubelka-Munk layer (core/optics/KubelkaMunk.h): x = reflectance, y = transmittance, per channel.
void opalKubelkaMunk(vec3 sigmaA, vec3 sigmaS, float g, float thickness, out vec3 reflectance, out vec3 transmittance) {
    vec3 k = 2.0 * sigmaA;
    vec3 s = max(vec3(0.0), 0.75 * sigmaS * (1.0 - g) - 0.25 * sigmaA);
    for (int c = 0; c < 3; ++c) {
        if (s[c] <= 1e-12) {
            reflectance[c] = 0.0;
            transmittance[c] = exp(-k[c] * thickness);
            continue;
        }
        float a = (s[c] + k[c]) / s[c];
        float b = sqrt(max(a * a - 1.0, 0.0));
        float x = b * s[c] * thickness;
        if (b < 1e-6) {
            float st = s[c] * thickness;
            reflectance[c] = st / (1.0 + st);
            transmittance[c] = 1.0 / (1.0 + st);
            continue;
        }
        float denominator = a * sinh(x) + b * cosh(x);
        reflectance[c] = sinh(x) / denominator;
        transmittance[c] = b / denominator;
    }
}

#endif
