// Coloured dots of one size: outlines, supervoxel centroids, markers. Pulled slightly toward the eye so that dots
// lying on the cloud's surface win the depth test against its points.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;

uniform mat4 uViewProjection;
uniform float uPointSize;
uniform float uDepthBias;  // NDC depth units toward the eye

out vec3 vColor;

void main() {
  gl_Position = uViewProjection * vec4(aPosition, 1.0);
  gl_Position.z -= uDepthBias * gl_Position.w;
  gl_PointSize = uPointSize;
  vColor = aColor;
}
