// The cloud's points. COLOR_MODE (defined by the renderer, one program per mode) picks where the colour comes from:
// 0 the sensor's RGB, 1 the supervoxel palette, 2 the label palette, 3 the curvature colour map.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
layout(location = 2) in uint aLabel;
layout(location = 3) in float aCurvature;
layout(location = 4) in int aSupervoxel;

uniform mat4 uViewProjection;
uniform float uPointSize;
uniform samplerBuffer uLabelPalette;       // rgb = colour, a = 1 plane, 0 curved (hatched); index = label
uniform samplerBuffer uSupervoxelPalette;  // rgb per supervoxel index
uniform sampler2D uColormap;               // curvature colour map, u = 0 flat … 1 most curved
uniform float uCurvatureMax;               // 1/m at u = 1
uniform uint uHighlight[16];               // highlighted labels (ViewOptions::highlight)
uniform int uHighlightCount;               // 0 = none: nothing dims

out vec3 vColor;
flat out float vHatch;

const vec3 kUnlabelled = vec3(115.0 / 255.0);

void main() {
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
  gl_PointSize = uPointSize;
  vHatch = 0.0;
#if COLOR_MODE == 0
  vColor = aColor;
#elif COLOR_MODE == 1
  vColor = aSupervoxel < 0 ? kUnlabelled : texelFetch(uSupervoxelPalette, aSupervoxel).rgb;
#elif COLOR_MODE == 2
  vec4 p = texelFetch(uLabelPalette, int(aLabel));
  vColor = p.rgb;
  vHatch = aLabel != 0u && p.a < 0.5 ? 1.0 : 0.0;
#else
  bool known = aLabel != 0u && !isnan(aCurvature);
  vColor = known ? texture(uColormap, vec2(clamp(abs(aCurvature) / uCurvatureMax, 0.0, 1.0), 0.5)).rgb : kUnlabelled;
#endif
  if (uHighlightCount > 0) {
    bool lit = false;
    for (int k = 0; k < uHighlightCount; ++k) lit = lit || aLabel == uHighlight[k];
    vColor = lit ? mix(vColor, vec3(1.0), 0.3) : vColor * 0.35;
  }
}
