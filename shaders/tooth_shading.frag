// Pass 2 of Larsen et al. 2012 (section 3): the radiance of the layered tooth.
//   (a) dentine multiple scattering: 12 taps on the enamel around the pixel, each lit by the
//       prefiltered environment along its normal, carried through the enamel to the dentine,
//       weighted by the dipole over the tap's annulus (corrected by the precomputed profile
//       Rd(r) for the distance between the mapped dentine points), carried back out to the eye,
//       and attenuated near the edges by a = p_t t^2;
//   (b) outward single scattering in the enamel and in the dentine under it (eq. 3), lit from
//       the mirror direction;
//       and, beyond the paper, the enamel's multiple scattering as a Kubelka-Munk layer;
//   (c) back-lit transmission through the whole tooth (eq. 1);
//   (d) reflection in the saliva coat and in the enamel under it (Fresnel, roughness exponent).
// Tone mapping (e) is the display pass's first step, so that "radiance" stays scene-linear.
//
// The default model (layeredTransport) replaces (a)-(c) by one physics: the layered slab's
// response walked by Monte Carlo once per material (core/optics/LayeredTransportTable.h), read
// by the enamel's thickness over the dentine and the dentine's thickness along the view (the
// slab), or by the enamel's thickness, the radius of curvature and the tooth's depth behind the
// point (the ball; the depth, the inward chord, for the light from its far side), lit by the
// environment's irradiance spread over the slab's exit profile (the 12 taps). Its terms:
// enamel_multiple = light that scattered in the enamel alone, dentine_multiple = light that
// entered the dentine, backlit = light through the tooth from the back face; enamel_single and
// dentine_single are in those and stay dark.
#include "include/environment.glsl"
#include "include/optics.glsl"
#include "include/sky_cone.glsl"
#include "include/plain_surface.glsl"

in vec2 uv;
layout(location = 0) out vec4 radiance;
layout(location = 1) out vec4 aovSalivaReflection;
layout(location = 2) out vec4 aovEnamelReflection;
layout(location = 3) out vec4 aovEnamelSingle;
layout(location = 4) out vec4 aovEnamelMultiple;
layout(location = 5) out vec4 aovDentineMultiple;
layout(location = 6) out vec4 aovBacklit;
layout(location = 7) out vec4 aovDentineSingle;

layout(binding = 0) uniform sampler2D enamelFrontPosition;
layout(binding = 1) uniform sampler2D enamelFrontNormal;
layout(binding = 2) uniform sampler2D enamelMap;       // xyz dentine position, w enamel thickness (mm)
layout(binding = 3) uniform sampler2D thicknessMap;    // r tooth, g dentine, along the view (mm)
layout(binding = 4) uniform sampler1D dentineProfile;
layout(binding = 5) uniform sampler2D enamelBackNormal;
layout(binding = 12) uniform sampler2D chordMap;        // mm: the tooth's chord along the inward normal
// The light through the tooth's own shape (render/ToothTransport.h), per part; w 0 where not walked.
layout(binding = 13) uniform sampler2D transportEnamel;
layout(binding = 14) uniform sampler2D transportDentine;
layout(binding = 15) uniform sampler2D transportFar;
layout(binding = 6) uniform sampler1D enamelTransportTable;  // by path length, [0, transportMaxPath]  // Rd(r) of the dentine, r in [0, profileRadius]

uniform mat4 viewProjection;
uniform vec3 eye;
uniform vec2 frameSize;
uniform vec3 enamelSigmaA, enamelSigmaS;
uniform float enamelG, enamelEta;
uniform vec3 dentineSigmaA, dentineSigmaS;
uniform float dentineG, dentineEta;
uniform bool saliva;
uniform float salivaEta;
uniform float pT;
uniform float roughnessExponent;
uniform bool enamelMultipleScattering;
uniform bool layeredTransport;
layout(binding = 10) uniform sampler2DArray layeredTable;  // layers: reflected (enamel), reflected (dentine), transmitted
uniform vec2 layeredMinThickness;  // enamel, dentine (mm): the first samples
uniform vec2 layeredMaxThickness;  // the last
uniform vec2 layeredSamples;
uniform float layeredDiffuseTransmittance;
layout(binding = 11) uniform sampler2DArray ballTable;  // share, <P1>, <P2> of near enamel, near dentine, far
uniform vec3 environmentMeanRadiance;  // E0 / pi
uniform vec3 ballRadii;  // the first and last radius (mm), the number of samples
uniform uint terms;
uniform vec2 tapOffset[12];  // mm, in the tangent plane
uniform vec3 tapWeight[12];
uniform float kernelRadius;
uniform float profileRadius;
uniform float transportMaxPath;
// The surfaces' roles by tooth index: 1 tooth, 2 gingiva, 3 cast base (scene/ToothKind.h), and
// the plain materials of gingiva [0] and cast bases [1].
layout(binding = 7) uniform usampler1D surfaceRoles;
uniform vec3 plainAlbedo[2];
uniform float plainEta[2];
uniform float plainGloss[2];

const uint SALIVA_REFLECTION = 1u, ENAMEL_REFLECTION = 2u, ENAMEL_SINGLE = 4u, ENAMEL_MULTIPLE = 8u,
           DENTINE_MULTIPLE = 16u, BACKLIT = 32u, DENTINE_SINGLE = 64u;

struct Entry {
    float salivaReflectance;
    float enamelReflectance;  // with the roughness exponent (section 2.5)
    float transmittance;      // air -> (saliva ->) enamel
};

// Crossing the coat and the enamel surface at cosine cosI (the saliva coat after Jensen et al.
// 1999: two interfaces, no thickness). Reciprocal, so it serves both ways.
Entry enterTooth(float cosI) {
    Entry e;
    float outer = saliva ? salivaEta : 1.0;
    e.salivaReflectance = saliva ? opalFresnel(cosI, 1.0, salivaEta) : 0.0;
    float cosCoat = saliva ? opalRefractedCosine(cosI, 1.0, salivaEta) : cosI;
    e.enamelReflectance = pow(opalFresnel(cosCoat, outer, enamelEta), roughnessExponent);
    e.transmittance = (1.0 - e.salivaReflectance) * (1.0 - e.enamelReflectance);
    return e;
}

// Light crossing enamel of thickness t along a direction with cosine mu inside it: the paper's
// eqs. 1 and 4, or the Kubelka-Munk layer, tabulated by path length on the CPU
// (core/optics/EnamelTransport.h). Eq. 4 there takes the phase function over the forward
// hemisphere rather than at its peak (p(0) = 97 per steradian for g = 0.96 would let more light
// through than came in).
// A table whose sample i holds the value at x = i / (n - 1) * range: read between texel centres.
vec3 lookUpTable(sampler1D table, float x, float range) {
    float n = float(textureSize(table, 0));
    return texture(table, (clamp(x / range, 0.0, 1.0) * (n - 1.0) + 0.5) / n).rgb;
}

vec3 enamelTransport(float t, float mu) { return lookUpTable(enamelTransportTable, t / max(mu, 0.05), transportMaxPath); }

vec3 profile(float r) { return lookUpTable(dentineProfile, r, profileRadius); }

// The layered table at enamel thickness e and dentine thickness d, on its square-root scale
// (LayeredTransportTable::lookUp).
vec3 layered(float layer, float e, float d) {
    vec2 x = sqrt(clamp((vec2(e, d) - layeredMinThickness) / (layeredMaxThickness - layeredMinThickness), 0.0, 1.0));
    return texture(layeredTable, vec3((x * (layeredSamples - 1.0) + 0.5) / layeredSamples, layer)).rgb;
}

// Where the ball's table is read for enamel thickness e and radius of curvature r (log2 scale
// in r): the same for its nine layers.
vec2 ballCoordinate(float e, float r) {
    float x = sqrt(clamp((e - layeredMinThickness.x) / (layeredMaxThickness.x - layeredMinThickness.x), 0.0, 1.0));
    float y = clamp(log2(r / ballRadii.x) / log2(ballRadii.y / ballRadii.x), 0.0, 1.0);
    return (vec2(x, y) * (vec2(layeredSamples.x, ballRadii.z) - 1.0) + 0.5) / vec2(layeredSamples.x, ballRadii.z);
}

vec3 ball(float layer, vec2 coordinate) { return texture(ballTable, vec3(coordinate, layer)).rgb; }

// The share of the flux that crosses the front face at cosine cosI outside: the coat's two
// interfaces with their bounces summed, as the walk crosses it (LayeredSlab.h).
float frontFaceTransmittance(float cosI) {
    if (!saliva) return 1.0 - opalFresnel(cosI, 1.0, enamelEta);
    float coat = opalFresnel(cosI, 1.0, salivaEta);
    float under = opalFresnel(opalRefractedCosine(cosI, 1.0, salivaEta), salivaEta, enamelEta);
    return (1.0 - coat) * (1.0 - under) / (1.0 - coat * under);
}

// The spread of the light of one part over the directions it leaves in, beside the front face's
// transmittance: a + b mu from the part's flux-weighted mean exit cosine (optics/LayeredSlab.h,
// exitSpread; frontFaceMoments = int T(mu) mu^k dmu, k = 1, 2, 3).
uniform vec3 frontFaceMoments;
uniform float exitCosine;  // of all the light together
float exitSpread(float meanCosine, float mu) {
    vec3 m = frontFaceMoments;
    float c = clamp(meanCosine, (m.y - m.z) / (m.x - m.y), m.z / m.y);
    float p = m.y - c * m.x, q = m.z - c * m.y;
    float scale = 1.0 / (2.0 * (q * m.x - p * m.y));
    return max(0.0, (q - p * mu) * scale);
}

// The tooth's front surface where a tap aimed at p lands: its pixel, position and normal, if the
// pixel shows the same tooth near where the tap was aimed (not another tooth, nor a surface
// across a step in depth). A tap that misses stands for the centre.
bool tapOnTooth(vec3 p, float tooth, out ivec2 tapPixel, out vec3 tapPosition, out vec3 tapNormal) {
    vec4 clip = viewProjection * vec4(p, 1.0);
    tapPixel = ivec2(floor((clip.xy / clip.w * 0.5 + 0.5) * frameSize));
    tapPosition = p;
    tapNormal = vec3(0.0);
    if (clip.w <= 0.0 || any(lessThan(tapPixel, ivec2(0))) || any(greaterThanEqual(tapPixel, ivec2(frameSize)))) return false;
    vec4 front = texelFetch(enamelFrontPosition, tapPixel, 0);
    vec4 normalAndTooth = texelFetch(enamelFrontNormal, tapPixel, 0);
    if (front.w <= 0.0 || normalAndTooth.w != tooth || distance(front.xyz, p) >= kernelRadius) return false;
    tapPosition = front.xyz;
    tapNormal = normalize(normalAndTooth.xyz);
    return true;
}

// Each term to its own output, and the chosen ones summed into the radiance.
void writeTerms(vec3 salivaReflection, vec3 enamelReflection, vec3 enamelSingle, vec3 enamelMultiple, vec3 dentineMultiple,
                vec3 backlit, vec3 dentineSingle) {
    aovSalivaReflection = vec4(salivaReflection, 1.0);
    aovEnamelReflection = vec4(enamelReflection, 1.0);
    aovEnamelSingle = vec4(enamelSingle, 1.0);
    aovEnamelMultiple = vec4(enamelMultiple, 1.0);
    aovDentineMultiple = vec4(dentineMultiple, 1.0);
    aovBacklit = vec4(backlit, 1.0);
    aovDentineSingle = vec4(dentineSingle, 1.0);
    vec3 total = vec3(0.0);
    if ((terms & SALIVA_REFLECTION) != 0u) total += salivaReflection;
    if ((terms & ENAMEL_REFLECTION) != 0u) total += enamelReflection;
    if ((terms & ENAMEL_SINGLE) != 0u) total += enamelSingle;
    if ((terms & ENAMEL_MULTIPLE) != 0u) total += enamelMultiple;
    if ((terms & DENTINE_MULTIPLE) != 0u) total += dentineMultiple;
    if ((terms & BACKLIT) != 0u) total += backlit;
    if ((terms & DENTINE_SINGLE) != 0u) total += dentineSingle;
    radiance = vec4(total, 1.0);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    radiance = aovSalivaReflection = aovEnamelReflection = aovEnamelSingle = vec4(0.0);
    aovEnamelMultiple = aovDentineMultiple = aovBacklit = aovDentineSingle = vec4(0.0);
    vec4 front = texelFetch(enamelFrontPosition, pixel, 0);
    if (front.w <= 0.0) return;

    vec4 normalAndTooth = texelFetch(enamelFrontNormal, pixel, 0);
    vec3 n = normalize(normalAndTooth.xyz);
    int toothIndex = int(normalAndTooth.w + 0.5);
    uint role = toothIndex < textureSize(surfaceRoles, 0) ? texelFetch(surfaceRoles, toothIndex, 0).r : 1u;
    if (role == 2u || role == 3u) {
        // Gingiva or a cast base: a plain material, no layers (its terms stay dark).
        int k = int(role) - 2;
        vec3 v = normalize(eye - front.xyz);
        vec3 mirrored = opalEnvironment(reflect(-v, n), 1.0);
        radiance = vec4(opalPlainSurfaceRadiance(plainAlbedo[k], plainEta[k], plainGloss[k], clamp(dot(n, v), 1e-3, 1.0),
                                                 opalIrradiance(n), mirrored), 1.0);
        return;
    }
    vec4 mapped = texelFetch(enamelMap, pixel, 0);
    vec2 viewThickness = texelFetch(thicknessMap, pixel, 0).xy;
    // The enamel layer under this point: eq. 5's thickness, but no thicker than the tooth is
    // along the view, so that an all-enamel edge (section 2.4) scatters as the thin layer it is.
    float t = viewThickness.x > 0.0 ? min(mapped.w, viewThickness.x) : mapped.w;
    vec3 x = front.xyz;
    vec3 v = normalize(eye - x);
    float cosV = clamp(dot(n, v), 1e-3, 1.0);
    Entry view = enterTooth(cosV);
    float muView = opalRefractedCosine(cosV, 1.0, enamelEta);
    Entry alongNormal = enterTooth(1.0);

    // (d) Reflection: the coat, then the enamel seen through it (the coat crossed twice).
    vec3 r = reflect(-v, n);
    vec3 mirrored = opalEnvironment(r, 1.0);
    vec3 salivaReflection = view.salivaReflectance * mirrored;
    float coat = 1.0 - view.salivaReflectance;
    vec3 enamelReflection = coat * coat * view.enamelReflectance * mirrored;

    vec3 tangent = normalize(cross(n, abs(n.y) < 0.9 ? vec3(0.0, 1.0, 0.0) : vec3(1.0, 0.0, 0.0)));
    vec3 bitangent = cross(n, tangent);
    vec4 walkedEnamel = texelFetch(transportEnamel, pixel, 0);
    if (layeredTransport && walkedEnamel.w > 0.5) {
        // The light walked through the tooth's own surfaces, as it leaves towards the eye (the
        // layers pass has turned it that way), through the front face and spread over the exit
        // angles as the walk of a ball sees it leave (less along the normal, more at a slant:
        // forward-scattering enamel).
        float exitShape = frontFaceTransmittance(cosV) * exitSpread(exitCosine, cosV);
        vec4 walkedDentine = texelFetch(transportDentine, pixel, 0), walkedFar = texelFetch(transportFar, pixel, 0);
        vec3 enamelScattered = walkedEnamel.rgb * exitShape, dentineScattered = walkedDentine.rgb * exitShape;
        vec3 transmitted = walkedFar.rgb * exitShape;
        // The mirror sees the environment where the reflected direction leaves the tooth, and the
        // tooth where it meets it again: there, the tooth's light as it leaves this point (its
        // neighbour's across a hollow is much the same), what comes through its surface and what
        // its surface mirrors of the environment in turn (a white tooth in a white world is as
        // white in its hollows as anywhere).
        float sky = opalSkyVisibility(r, opalFromOctahedral(vec2(walkedDentine.w, walkedFar.w)), walkedEnamel.w - 1.0);
        float reflectance = view.salivaReflectance + coat * coat * view.enamelReflectance;
        vec3 seen = mix(enamelScattered + dentineScattered + transmitted + reflectance * mirrored, mirrored, sky);
        writeTerms(view.salivaReflectance * seen, coat * coat * view.enamelReflectance * seen, vec3(0.0), enamelScattered,
                   dentineScattered, transmitted, vec3(0.0));
        return;
    }
    if (layeredTransport) {
        // The irradiance spread over the slab's exit profile: light that leaves here entered
        // around here, out to millimetres in the enamel's light guide.
        // The same taps measure how the tooth curves there: the angle between the normals over
        // the distance between the points, where the surface bends away (a hollow bends light
        // no way a ball does: it counts as flat); and they average its depth behind the surface.
        vec3 spread = vec3(0.0);
        float bend = 0.0, reach = 0.0;
        float centreChord = texelFetch(chordMap, pixel, 0).r;
        float chordSum = 0.0, chordWeight = 0.0;
        for (int i = 0; i < 12; ++i) {
            ivec2 tapPixel;
            vec3 tapPosition, tapNormal;
            if (tapOnTooth(x + tapOffset[i].x * tangent + tapOffset[i].y * bitangent, normalAndTooth.w, tapPixel, tapPosition,
                           tapNormal)) {
                vec3 offset = tapPosition - x;
                reach += length(offset);
                if (dot(tapNormal - n, offset) > 0.0) bend += acos(clamp(dot(n, tapNormal), -1.0, 1.0));
                chordSum += tapWeight[i].g * texelFetch(chordMap, tapPixel, 0).r;
            } else {
                tapNormal = n;
                chordSum += tapWeight[i].g * centreChord;
            }
            chordWeight += tapWeight[i].g;
            spread += tapWeight[i] * opalIrradiance(tapNormal);
        }
        float radius = bend > 1e-4 ? reach / bend : ballRadii.y;
        // The slab under this pixel: the enamel over the dentine, and the dentine as the view
        // crosses it; where the view meets no dentine, all enamel, as thick as the tooth is along
        // the view. (Along the view, not across the layer: at a silhouette the view grazes a
        // shell whose light has to come round the curve, not through a thin pane.)
        float e = t, d = viewThickness.y;
        if (viewThickness.y <= 0.0 && viewThickness.x > 0.0) e = 0.5 * viewThickness.x;
        // Light leaving a smooth dielectric spreads as its transmittance, normalised over the
        // hemisphere so that the exitance is table x irradiance.
        float exitShape = frontFaceTransmittance(cosV) / layeredDiffuseTransmittance;  // opalIrradiance is E / pi
        vec3 backNormal = normalize(texelFetch(enamelBackNormal, pixel, 0).xyz);
        // The tooth is the ball round its dentine, lit through the irradiance's bands: band 1
        // the odd part of E, band 2 the even part less the mean (LayeredSlab.h, simulateBall),
        // except where it is a thin plate: the view meets little or no dentine, crosses under
        // 1-2.5 mm of tooth and looks at the surface (an incisal edge), where it is the slab, lit
        // in front and behind. (Near a silhouette, or beside the dentine's edge in a thick
        // crown, the view misses the dentine only by grazing a curved shell whose light comes
        // round the curve, from enamel over dentine: the ball.)
        vec3 front = opalIrradiance(n), back = opalIrradiance(-n);
        vec3 band1 = 0.5 * (front - back), band2 = 0.5 * (front + back) - environmentMeanRadiance;
        vec2 at = ballCoordinate(t, radius);
        vec3 ballLight[3];
        vec3 share[3];
        for (int k = 0; k < 3; ++k) share[k] = ball(float(3 * k), at);
        // The far side is another matter: how much of the light that entered there comes
        // through depends on how far away it is, which the curvature does not say (a cusp curves
        // as tightly as a root, but behind it lies the whole crown). The ball for that part is the
        // one whose diameter is the tooth's chord along the inward normal, averaged over the taps
        // like the light (the chord jumps where the inward ray passes from one wall to another;
        // the light that crosses does not).
        // What the ball of the curvature sends out in all stays (so that a tooth that absorbs
        // nothing returns all the light of a uniform world); the far part's share of it is the
        // deep ball's, and the near parts keep their proportions in the rest.
        float chord = chordSum / max(chordWeight, 1e-6);
        vec2 atFar = ballCoordinate(t, 0.5 * chord);
        vec3 total = share[0] + share[1] + share[2];
        vec3 farShare = min(ball(6.0, atFar), total);
        vec3 nearScale = (total - farShare) / max(share[0] + share[1], vec3(1e-6));
        for (int k = 0; k < 2; ++k)
            ballLight[k] = share[k] * nearScale *
                           max(vec3(0.0), environmentMeanRadiance + ball(float(3 * k + 1), at) * band1 + ball(float(3 * k + 2), at) * band2);
        ballLight[2] = farShare * max(vec3(0.0), environmentMeanRadiance + ball(7.0, atFar) * band1 + ball(8.0, atFar) * band2);
        float plate = (1.0 - smoothstep(0.5, 2.0, viewThickness.y)) * (1.0 - smoothstep(1.0, 2.5, viewThickness.x)) *
                      smoothstep(0.35, 0.7, cosV);
        float rounded = 1.0 - plate;
        vec3 enamelScattered = mix(layered(0.0, e, d) * spread, ballLight[0], rounded) * exitShape;
        vec3 dentineScattered = mix(layered(1.0, e, d) * spread, ballLight[1], rounded) * exitShape;
        vec3 slabThrough = viewThickness.x > 0.0 ? layered(2.0, e, d) * opalIrradiance(backNormal) : vec3(0.0);
        vec3 transmitted = mix(slabThrough, ballLight[2], rounded) * exitShape;
        writeTerms(salivaReflection, enamelReflection, vec3(0.0), enamelScattered, dentineScattered, transmitted, vec3(0.0));
        return;
    }

    // (b) Outward single scattering (eq. 3), lit from the mirror direction. Directions inside
    // the enamel: the light travels along `inward`, leaves towards the eye along `outward`.
    vec3 inward = refract(-r, n, 1.0 / enamelEta);
    vec3 outward = -refract(-v, n, 1.0 / enamelEta);
    vec3 enamelSingle = opalOutwardSingleScattering(view.transmittance, view.transmittance, enamelSigmaA, enamelSigmaS,
                                                    enamelG, t, muView, muView, dot(inward, outward)) * mirrored;

    // Beyond the paper: the enamel's multiple backscatter, under diffuse light from the
    // environment's irradiance.
    vec3 irradiance = opalIrradiance(n);
    vec3 enamelMultiple = vec3(0.0);
    if (enamelMultipleScattering) {
        vec3 layerReflectance, layerTransmittance;
        opalKubelkaMunk(enamelSigmaA, enamelSigmaS, enamelG, t, layerReflectance, layerTransmittance);
        enamelMultiple = alongNormal.transmittance * view.transmittance * layerReflectance * irradiance;
    }


    // (a) Dentine multiple scattering with the 12-tap kernel.
    vec3 scattered = vec3(0.0);
    for (int i = 0; i < 12; ++i) {
        // i. the tap's position on the enamel; a tap that misses the tooth uses the centre.
        ivec2 tapPixel;
        vec3 tapPosition, tapNormal;
        float tapThickness = t;
        vec3 tapDentine = mapped.xyz;
        if (tapOnTooth(x + tapOffset[i].x * tangent + tapOffset[i].y * bitangent, normalAndTooth.w, tapPixel, tapPosition,
                       tapNormal)) {
            vec4 tapMapped = texelFetch(enamelMap, tapPixel, 0);
            tapThickness = tapMapped.w;  // ii. the enamel thickness at the tap
            tapDentine = tapMapped.xyz;
        } else {
            tapNormal = n;
        }
        // iii. incident radiance along the normal from the prefiltered environment; iv. through
        // the enamel to the dentine.
        vec3 atDentine = opalIrradiance(tapNormal) * alongNormal.transmittance * enamelTransport(tapThickness, 1.0);
        // v. the dipole: the tap's annulus weight, corrected for the distance between the two
        // dentine points (the dentine is a shrunken copy, so its points lie closer together).
        float planeRadius = length(tapOffset[i]);
        float dentineRadius = distance(tapDentine, mapped.xyz);
        vec3 correction = profile(dentineRadius) / max(profile(planeRadius), vec3(1e-8));
        scattered += tapWeight[i] * clamp(correction, vec3(0.0), vec3(4.0)) * atDentine;
    }
    // vi. out through the enamel towards the eye; vii. the edge attenuation a = p_t t^2 with t
    // the tooth's thickness along the view.
    float attenuation = clamp(pT * viewThickness.x * viewThickness.x, 0.0, 1.0);
    vec3 dentineMultiple = scattered * enamelTransport(t, muView) * view.transmittance * attenuation;

    // (b) continued: outward single scattering in the dentine (eq. 3, the dentine semi-infinite),
    // under the enamel: through the enamel and the enamel-dentine interface both ways, with the
    // directions refracted once more at that interface. Attenuated near the edges like the
    // dentine's other light.
    vec3 dentineSingle = vec3(0.0);
    if (muView > 0.0) {
        vec3 inwardDentine = refract(inward, n, enamelEta / dentineEta);
        vec3 outwardDentine = -refract(-outward, n, enamelEta / dentineEta);
        float muDentine = opalRefractedCosine(muView, enamelEta, dentineEta);
        float acrossInterface = 1.0 - opalFresnel(muView, enamelEta, dentineEta);
        vec3 throughEnamel = enamelTransport(t, muView);
        dentineSingle = opalOutwardSingleScattering(view.transmittance * acrossInterface, view.transmittance * acrossInterface,
                                                    dentineSigmaA, dentineSigmaS, dentineG, 1e3, muDentine, muDentine,
                                                    dot(inwardDentine, outwardDentine)) *
                        throughEnamel * throughEnamel * attenuation * mirrored;
    }

    // (c) Back-lit transmission through the whole tooth: enamel, then dentine. The paper's eq. 1
    // carries the radiance from straight behind, unscattered. With the enamel's multiple
    // scattering, what comes through is diffuse: the irradiance on the back surface, through the
    // enamel layer (Kubelka-Munk) and the dentine (diffusion, exp(-sigma_tr d)).
    float enamelPath = max(viewThickness.x - viewThickness.y, 0.0);
    float dentinePath = viewThickness.y;
    vec3 backlit = vec3(0.0);
    if (viewThickness.x > 0.0) {
        if (enamelMultipleScattering) {
            vec3 dentineTransport = sqrt(3.0 * dentineSigmaA * (dentineSigmaA + dentineSigmaS * (1.0 - dentineG)));
            vec3 backNormal = normalize(texelFetch(enamelBackNormal, pixel, 0).xyz);
            backlit = view.transmittance * alongNormal.transmittance * enamelTransport(enamelPath, 1.0) *
                      exp(-dentineTransport * dentinePath) * opalIrradiance(backNormal);
        } else {
            vec3 through = exp(-(enamelSigmaA + enamelSigmaS) * enamelPath - (dentineSigmaA + dentineSigmaS) * dentinePath);
            backlit = view.transmittance * alongNormal.transmittance * through * opalEnvironment(-v, 2.0);
        }
    }

    writeTerms(salivaReflection, enamelReflection, enamelSingle, enamelMultiple, dentineMultiple, backlit, dentineSingle);
}
