// Positions and view-direction thicknesses from the four layers' depths. The geometry draws
// write depth and normals only; reconstructing the positions here costs the same for any
// number of triangles, where writing them from the draws cost a 16-byte target per fragment of
// every triangle.
in vec2 uv;

layout(binding = 0) uniform sampler2D enamelFrontDepth;
layout(binding = 1) uniform sampler2D enamelBackDepth;
layout(binding = 2) uniform sampler2D dentineFrontDepth;
layout(binding = 3) uniform sampler2D dentineBackDepth;

uniform mat4 inverseViewProjection;

layout(location = 0) out vec4 enamelFront;   // xyz world position, w coverage
layout(location = 1) out vec4 enamelBack;
layout(location = 2) out vec4 dentineFront;
layout(location = 3) out vec4 dentineBack;
layout(location = 4) out vec2 thickness;     // r through the tooth, g through the dentine (mm)

// The world position seen at this pixel at window depth `depth`; w = 0 where the layer's
// depth was left at its clear value (1 for a nearest layer, 0 for a farthest one).
vec4 positionAt(ivec2 pixel, sampler2D depthMap, float clearDepth) {
    float depth = texelFetch(depthMap, pixel, 0).r;
    if (depth == clearDepth) return vec4(0.0);
    vec2 ndc = (vec2(pixel) + 0.5) / vec2(textureSize(depthMap, 0)) * 2.0 - 1.0;
    vec4 world = inverseViewProjection * vec4(ndc, depth * 2.0 - 1.0, 1.0);
    return vec4(world.xyz / world.w, 1.0);
}

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    enamelFront = positionAt(pixel, enamelFrontDepth, 1.0);
    enamelBack = positionAt(pixel, enamelBackDepth, 0.0);
    dentineFront = positionAt(pixel, dentineFrontDepth, 1.0);
    dentineBack = positionAt(pixel, dentineBackDepth, 0.0);
    float tooth = enamelFront.w > 0.0 && enamelBack.w > 0.0 ? distance(enamelFront.xyz, enamelBack.xyz) : 0.0;
    float dentine = dentineFront.w > 0.0 && dentineBack.w > 0.0 ? distance(dentineFront.xyz, dentineBack.xyz) : 0.0;
    thickness = vec2(tooth, dentine);
}
