// ModelLoader: the viewer's AR models, loaded off the UI thread so that a large or slow model file never holds the
// window. GL-free, tested without a window.
#pragma once

#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "arsurf/core/mesh.h"

namespace arsurf::app {

class ModelLoader {
 public:
  struct Entry {
    bool done = false;                          // loaded or failed; false while loading
    std::shared_ptr<const core::Model> model;   // when loaded
    std::string error;                          // when it failed: the message naming the file and the fault
  };

  // Starts loading `spec` (builtin:NAME or a .gltf/.glb file) unless it is loaded or loading; one that failed is
  // tried again when `retryFailed` (the user picked it again, having perhaps fixed the file). Built-in models are
  // made at once (milliseconds, no file); files load on a detached thread of their own that owns what it uses, so
  // neither a request nor the viewer's closing ever waits for one.
  void request(const std::string& spec, bool retryFailed = true);
  // What became of `spec`: nothing when it was never requested.
  std::optional<Entry> get(const std::string& spec) const;
  // Blocks until `spec` is loaded or failed (scripts and tests: --screenshot with --place). False on timeout or
  // when it was never requested.
  bool wait(const std::string& spec, double timeoutSeconds) const;

 private:
  struct Shared {
    mutable std::mutex mutex;
    mutable std::condition_variable changed;
    std::map<std::string, Entry> entries;
  };
  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
};

}  // namespace arsurf::app
