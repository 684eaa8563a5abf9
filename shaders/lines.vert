// Line segments of any width: the geometry shader widens each into a screen-space quad (core profiles have no wide
// lines). Pulled slightly toward the eye like the dots.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;

uniform mat4 uViewProjection;
uniform float uDepthBias;

out vec3 vColorIn;

void main() {
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
  gl_Position.z -= uDepthBias * gl_Position.w;
  vColorIn = aColor;
}
