// Round splats, a touch darker toward the rim so that dense clouds read as surfaces; curved surfaces hatched.
in vec3 vColor;
flat in float vHatch;

uniform float uPointSize;

out vec4 fragColor;

void main() {
  vec3 c = vColor;
  if (uPointSize >= 3.0) {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    float r2 = dot(d, d);
    if (r2 > 1.0) discard;
    c *= 1.0 - 0.22 * r2;
  }
  if (vHatch > 0.5 && mod(floor((gl_FragCoord.x + gl_FragCoord.y) / 4.0), 3.0) < 1.0) c *= 0.55;
  fragColor = vec4(c, 1.0);
}
