// The sky a point of the tooth sees (layers/SkyCone.h): the directions within a cone round its
// axis, whose solid angle is `openness` of the hemisphere, leave the tooth; the others meet it
// again. The layers pass carries the cone to the shading in the spare w channels of the walked
// light's targets: the openness after the walked flag (enamel's w: 0 not walked, 1 + openness
// walked), the axis in octahedral coordinates (the dentine's and the far side's w).

vec2 opalOctahedral(vec3 d) {
    d /= abs(d.x) + abs(d.y) + abs(d.z);
    vec2 signs = vec2(d.x >= 0.0 ? 1.0 : -1.0, d.y >= 0.0 ? 1.0 : -1.0);
    return d.z >= 0.0 ? d.xy : (1.0 - abs(d.yx)) * signs;
}

vec3 opalFromOctahedral(vec2 e) {
    vec3 d = vec3(e, 1.0 - abs(e.x) - abs(e.y));
    if (d.z < 0.0) {
        vec2 signs = vec2(d.x >= 0.0 ? 1.0 : -1.0, d.y >= 0.0 ? 1.0 : -1.0);
        d.xy = (1.0 - abs(d.yx)) * signs;
    }
    return normalize(d);
}

// How much of direction d is sky: 1 within the cone, falling to 0 a little outside it (the cone
// is a stand-in for the open directions, whose edge is no circle). An open point's cone is its
// whole hemisphere, so that every direction a mirror there sends the view along is sky.
float opalSkyVisibility(vec3 d, vec3 axis, float openness) {
    float edge = 1.0 - openness;  // the cosine of the cone's half-angle
    return smoothstep(edge - 0.25, edge, dot(d, axis));
}
