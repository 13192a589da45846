in vec3 worldPosition;
in vec3 worldNormal;
in vec4 vertexColour;

uniform float toothIndex;

layout(location = 0) out vec4 frontPosition;  // xyz in mm, w = coverage (0 where no tooth)
layout(location = 1) out vec4 frontNormal;    // xyz unit normal facing the viewer, w = tooth index

void main() {
    // Crown shells are open at the cervical margin: their inside shows through the opening, and
    // is shaded as a surface facing the viewer.
    vec3 n = normalize(worldNormal);
    if (!gl_FrontFacing) n = -n;
    frontPosition = vec4(worldPosition, 1.0);
    frontNormal = vec4(n, toothIndex);
}
