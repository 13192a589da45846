// Looks the environment up in six directions (one per pixel column) at the mirror level; the
// third lies just beside -Z, off the seam where the map's two edges are blended.
#include "include/environment.glsl"

out vec4 result;

void main() {
    const vec3 directions[6] = vec3[6](vec3(0, 0, 1), vec3(1, 0, 0), normalize(vec3(0.1, 0, -1)), vec3(-1, 0, 0), vec3(0, 1, 0), vec3(0, -1, 0));
    result = vec4(opalEnvironment(directions[int(gl_FragCoord.x)], 0.0), 1.0);
}
