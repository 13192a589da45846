// The thicknesses along the view ray: r through the tooth (farthest enamel minus nearest), g
// through the dentine, in mm. Zero where the ray misses.
in vec2 uv;
out vec2 thickness;

layout(binding = 0) uniform sampler2D enamelFront;
layout(binding = 1) uniform sampler2D enamelBack;
layout(binding = 2) uniform sampler2D dentineFront;
layout(binding = 3) uniform sampler2D dentineBack;

void main() {
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 ef = texelFetch(enamelFront, pixel, 0), eb = texelFetch(enamelBack, pixel, 0);
    vec4 df = texelFetch(dentineFront, pixel, 0), db = texelFetch(dentineBack, pixel, 0);
    float tooth = ef.w > 0.0 && eb.w > 0.0 ? distance(ef.xyz, eb.xyz) : 0.0;
    float dentine = df.w > 0.0 && db.w > 0.0 ? distance(df.xyz, db.xyz) : 0.0;
    thickness = vec2(tooth, dentine);
}
