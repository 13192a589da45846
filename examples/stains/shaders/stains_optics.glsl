// The stain film's optics in GLSL, term for term as StainOptics.cpp (the tests compare them).
#ifndef OPAL_STAINS_OPTICS_GLSL
#define OPAL_STAINS_OPTICS_GLSL

float opalExponentialIntegral1(float x) {
    if (x < 1.0) {
        float sum = 0.0, term = 1.0;
        for (int k = 1; k < 16; ++k) {
            term *= -x / float(k);
            sum += term / float(k);
        }
        return -0.5772156649 - log(x) - sum;
    }
    float b = x + 1.0, c = 1e30, d = 1.0 / b, h = d;
    for (int i = 1; i < 24; ++i) {
        float a = -float(i * i);
        b += 2.0;
        d = 1.0 / (a * d + b);
        c = b + a / c;
        h *= c * d;
    }
    return h * exp(-x);
}

float opalDiffuseTransmittance(float tau) {
    if (tau <= 1e-6) return 1.0;
    float e1 = opalExponentialIntegral1(tau);
    float e2 = exp(-tau) - tau * e1;
    float e3 = 0.5 * (exp(-tau) - tau * e2);
    return 2.0 * e3;
}

vec3 opalStainedRadiance(vec3 radiance, vec3 saliva, vec3 enamel, vec3 tau, float mu) {
    vec3 outOfFilm = exp(-tau / max(mu, 1e-3));
    vec3 into = vec3(opalDiffuseTransmittance(tau.r), opalDiffuseTransmittance(tau.g), opalDiffuseTransmittance(tau.b));
    return saliva + enamel * outOfFilm * outOfFilm + (radiance - saliva - enamel) * into * outOfFilm;
}

float opalStainAmount(float height, float margin, float band, float overall) {
    if (height < margin) return 0.0;
    return clamp(overall + 1.0 - smoothstep(0.0, band, height - margin), 0.0, 1.0);
}

#endif
