// Round dots; uRim > 0 draws a dark ring of that share of the radius (markers stand out on any background).
in vec3 vColor;

uniform float uPointSize;
uniform float uRim;

out vec4 fragColor;

void main() {
  vec3 c = vColor;
  if (uPointSize >= 3.0) {
    vec2 d = gl_PointCoord * 2.0 - 1.0;
    float r = length(d);
    if (r > 1.0) discard;
    if (uRim > 0.0 && r > 1.0 - uRim) c = vec3(0.06);
  }
  fragColor = vec4(c, 1.0);
}
