// Each segment → a quad uWidth pixels wide, with square caps half a width long so that polylines join without gaps.
layout(lines) in;
layout(triangle_strip, max_vertices = 4) out;

in vec3 vColorIn[];
out vec3 vColor;

uniform vec2 uViewport;  // pixels
uniform float uWidth;    // pixels

void main() {
  vec4 p0 = gl_in[0].gl_Position, p1 = gl_in[1].gl_Position;
  if (p0.w <= 0.0 || p1.w <= 0.0) return;  // behind the eye: dropped rather than drawn wrong
  vec2 s0 = p0.xy / p0.w * 0.5 * uViewport, s1 = p1.xy / p1.w * 0.5 * uViewport;
  vec2 dir = s1 - s0;
  float len = length(dir);
  dir = len > 1e-4 ? dir / len : vec2(1.0, 0.0);
  vec2 n = vec2(-dir.y, dir.x) * 0.5 * uWidth;
  vec2 cap = dir * 0.5 * uWidth;
  vec2 toNdc = 2.0 / uViewport;
  vec2 o[4] = vec2[4](-cap + n, -cap - n, cap + n, cap - n);
  for (int i = 0; i < 4; ++i) {
    vec4 p = i < 2 ? p0 : p1;
    gl_Position = vec4(p.xy + o[i] * toNdc * p.w, p.z, p.w);
    vColor = vColorIn[i < 2 ? 0 : 1];
    EmitVertex();
  }
  EndPrimitive();
}
