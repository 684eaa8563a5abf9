// uMode 0: flat colour; 1: text (coverage from the font atlas); 2: the colour map along u (the colour bar);
// 3: flat colour hatched like the curved surfaces (legend swatches).
in vec2 vUv;
in vec4 vColor;

uniform int uMode;
uniform sampler2D uFont;
uniform sampler2D uColormap;

out vec4 fragColor;

void main() {
  if (uMode == 1) {
    fragColor = vec4(vColor.rgb, vColor.a * texture(uFont, vUv).r);
  } else if (uMode == 2) {
    fragColor = vec4(texture(uColormap, vec2(vUv.x, 0.5)).rgb, vColor.a);
  } else {
    vec3 c = vColor.rgb;
    if (uMode == 3 && mod(floor((gl_FragCoord.x + gl_FragCoord.y) / 4.0), 3.0) < 1.0) c *= 0.55;
    fragColor = vec4(c, vColor.a);
  }
}
