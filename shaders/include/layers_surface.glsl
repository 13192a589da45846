// What every layer draw writes besides depth: the normal as the scan's winding gives it
// (outward). Crown shells are open at the margin, and where their inside shows the normal is
// turned to face the viewer. w carries the tooth's index.
vec4 layerNormal(vec3 worldNormal, float toothIndex) {
    vec3 n = normalize(worldNormal);
    return vec4(gl_FrontFacing ? n : -n, toothIndex);
}
