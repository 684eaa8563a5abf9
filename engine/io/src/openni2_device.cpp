// openDevice: PCL's OpenNI2Grabber behind io::Device; its clouds copied into core::Cloud.
#include <pcl/io/openni2_grabber.h>
#include <pcl/point_types.h>

#include <mutex>

#include "arsurf/io/device.h"

namespace arsurf::io {

namespace {

constexpr const char* kScheme = "openni2";

class OpenNI2Device final : public Device {
 public:
  explicit OpenNI2Device(std::unique_ptr<pcl::io::OpenNI2Grabber> grabber) : grabber_(std::move(grabber)) {}
  ~OpenNI2Device() override { OpenNI2Device::stop(); }

  std::string name() const override { return std::string(kScheme) + ": " + grabber_->getName(); }

  core::Status start(std::function<void(core::Cloud)> onFrame) override {
    std::lock_guard lock(mutex_);
    if (started_) return core::makeError(name() + ": already streaming");
    onFrame_ = std::move(onFrame);
    std::function<void(const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr&)> cb =
        [this](const pcl::PointCloud<pcl::PointXYZRGBA>::ConstPtr& c) { deliver(*c); };
    connection_ = grabber_->registerCallback(cb);
    try {
      grabber_->start();
    } catch (const std::exception& e) {
      connection_.disconnect();
      return core::makeError(name() + ": cannot start streaming (" + e.what() + ")");
    }
    started_ = true;
    return {};
  }

  void stop() override {
    std::lock_guard lock(mutex_);
    if (!started_) return;
    try {
      grabber_->stop();
    } catch (const std::exception&) {
      // A device unplugged mid-stream throws here; it is stopped either way.
    }
    connection_.disconnect();
    started_ = false;
  }

 private:
  void deliver(const pcl::PointCloud<pcl::PointXYZRGBA>& in) {
    core::Cloud c;
    c.width = in.width;
    c.height = in.height;
    c.positions.resize(in.size());
    c.colors.resize(in.size());
    for (std::size_t i = 0; i < in.size(); ++i) {
      const auto& p = in[i];
      c.positions[i] = std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) ? Eigen::Vector3f(p.x, p.y, p.z)
                                                                                      : core::missingPoint();
      c.colors[i] = {p.r, p.g, p.b};
    }
    double fx = 0, fy = 0, cx = 0, cy = 0;
    grabber_->getDepthCameraIntrinsics(fx, fy, cx, cy);
    if (fx > 0 && fy > 0) c.intrinsics = core::Intrinsics{fx, fy, cx, cy};
    if (onFrame_) onFrame_(std::move(c));
  }

  std::unique_ptr<pcl::io::OpenNI2Grabber> grabber_;
  std::mutex mutex_;
  std::function<void(core::Cloud)> onFrame_;
  boost::signals2::connection connection_;
  bool started_ = false;
};

}  // namespace

bool isDeviceSpec(const std::string& spec) {
  return spec == kScheme || spec.rfind(std::string(kScheme) + ":", 0) == 0;
}

core::Result<std::unique_ptr<Device>> openDevice(const std::string& spec) {
  if (!isDeviceSpec(spec)) return core::makeError(spec + ": not a device (devices: openni2, openni2:URI)");
  const std::string uri = spec.size() > 8 ? spec.substr(8) : "";
  try {
    auto grabber = std::make_unique<pcl::io::OpenNI2Grabber>(uri);
    return std::unique_ptr<Device>(std::make_unique<OpenNI2Device>(std::move(grabber)));
  } catch (const std::exception& e) {
    const std::string what = e.what();
    if (what.find("No devices connected") != std::string::npos)
      return core::makeError(spec + ": no device found (is the camera plugged in and readable by this user?)");
    // PCL's messages start with the function and source line that threw; the reason follows the last " : ".
    const auto at = what.rfind(" : ");
    return core::makeError(spec + ": cannot open the device (" + (at == std::string::npos ? what : what.substr(at + 3)) +
                           ")");
  }
}

}  // namespace arsurf::io
