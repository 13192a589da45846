// Fresnel reflectance of a smooth dielectric interface, unpolarised (the exact formula, not
// Schlick's): eta = eta_transmitted / eta_incident, cosI the cosine on the incident side.
#ifndef OPAL_FRESNEL_GLSL
#define OPAL_FRESNEL_GLSL

float opalFresnelDielectric(float cosI, float eta) {
    cosI = clamp(cosI, 0.0, 1.0);
    float sin2T = (1.0 - cosI * cosI) / (eta * eta);
    if (sin2T >= 1.0) return 1.0;  // total internal reflection
    float cosT = sqrt(1.0 - sin2T);
    float rs = (cosI - eta * cosT) / (cosI + eta * cosT);
    float rp = (eta * cosI - cosT) / (eta * cosI + cosT);
    return 0.5 * (rs * rs + rp * rp);
}

#endif
