// The depth noise of a structured-light / time-of-flight camera as a function of depth.
#pragma once

namespace arsurf::core {

// Axial (depth) noise σ(z) = a + b·(z − z0)² in metres, z the depth in metres.
// Defaults: Nguyen, Izadi, Lovell, "Modeling Kinect Sensor Noise for Improved 3D Reconstruction and Tracking"
// (3DIMPVT 2012), eq. 2: σ_z = 0.0012 + 0.0019 (z − 0.4)² for a surface facing the sensor.
// The built-in scenes add noise with this model and the detector measures flatness against it.
struct DepthNoise {
  double a = 0.0012;
  double b = 0.0019;
  double z0 = 0.4;
  double sigma(double z) const { return a + b * (z - z0) * (z - z0); }
  bool operator==(const DepthNoise&) const = default;
};

}  // namespace arsurf::core
