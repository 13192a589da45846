// The display transform of the chosen plugin (generated as display_transform.glsl) over a grid of
// scene-linear colours: x runs the red channel over [0, 4), y the green, blue is their mean.
#include "display_transform.glsl"

out vec4 result;
uniform vec2 size;

void main() {
    vec3 linear = vec3(4.0 * gl_FragCoord.x / size.x, 4.0 * gl_FragCoord.y / size.y, 0.0);
    linear.b = 0.5 * (linear.r + linear.g);
    result = vec4(opalDisplayTransform(linear), 1.0);
}
