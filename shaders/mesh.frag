// Base colour × texture, lit by a light over the viewer's shoulder plus ambient (unlit materials as they are).
// Parts without normals shade flat from the screen-space derivatives of the position.
in vec3 vWorld;
in vec3 vNormal;
in vec2 vUv;

uniform vec4 uBaseColor;
uniform bool uHasTexture;
uniform bool uHasNormals;
uniform bool uUnlit;
uniform sampler2D uTexture;
uniform vec3 uEye;
uniform vec3 uLightDir;  // unit, toward the light

out vec4 fragColor;

void main() {
  vec4 base = uBaseColor;
  if (uHasTexture) base *= texture(uTexture, vUv);
  if (base.a < 0.5) discard;  // alpha-masked cut-outs; no blending keeps the result order-independent
  if (uUnlit) {
    fragColor = vec4(base.rgb, 1.0);
    return;
  }
  vec3 n = uHasNormals ? normalize(vNormal) : normalize(cross(dFdx(vWorld), dFdy(vWorld)));
  vec3 toEye = normalize(uEye - vWorld);
  if (dot(n, toEye) < 0.0) n = -n;  // two-sided
  float diffuse = max(dot(n, uLightDir), 0.0);
  vec3 h = normalize(uLightDir + toEye);
  float specular = pow(max(dot(n, h), 0.0), 32.0) * 0.15;
  fragColor = vec4(base.rgb * (0.35 + 0.65 * diffuse) + vec3(specular), 1.0);
}
