// Live depth cameras: an OpenNI2 device (Kinect / Xtion / Orbbec class) through PCL's OpenNI2Grabber.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "arsurf/core/cloud.h"
#include "arsurf/core/result.h"

namespace arsurf::io {

class Device {
 public:
  virtual ~Device() = default;
  virtual std::string name() const = 0;  // "openni2: PrimeSense Carmine 1.09 (1d27/0601)"
  // Starts streaming: `onFrame` runs on the device's own thread with each frame, an organized cloud in the camera
  // frame (+x right, +y down, +z ahead; metres) with colours and the depth camera's intrinsics. Until stop().
  virtual core::Status start(std::function<void(core::Cloud)> onFrame) = 0;
  virtual void stop() = 0;  // returns once no more callbacks run
};

// True for the device specs openDevice takes: "openni2" and "openni2:URI".
bool isDeviceSpec(const std::string& spec);

// Opens "openni2" (the first device found) or "openni2:URI" (a device URI as OpenNI2 lists it, or "#N", the N-th
// device from 1). With no device connected: the error "openni2: no device found (is the camera plugged in and
// readable by this user?)" — at once, never a hang.
core::Result<std::unique_ptr<Device>> openDevice(const std::string& spec);

}  // namespace arsurf::io
