// ModelLoader: a thread per model file, the result handed over under a mutex.
#include "model_loader.h"

#include <chrono>
#include <new>
#include <thread>

#include "arsurf/scene/builtin.h"
#include "input.h"

namespace arsurf::app {

namespace {

// loadModel's result as an entry; an exception (out of memory) is an error like any other.
ModelLoader::Entry load(const std::string& spec) {
  ModelLoader::Entry e;
  e.done = true;
  try {
    auto m = loadModel(spec);
    if (m)
      e.model = std::make_shared<const core::Model>(std::move(m.value()));
    else
      e.error = m.error().message;
  } catch (const std::bad_alloc&) {
    e.error = spec + ": out of memory while loading the model";
  } catch (const std::exception& ex) {
    e.error = spec + ": " + ex.what();
  }
  return e;
}

}  // namespace

void ModelLoader::request(const std::string& spec, bool retryFailed) {
  {
    std::lock_guard lock(shared_->mutex);
    const auto it = shared_->entries.find(spec);
    if (it != shared_->entries.end() && (!it->second.done || it->second.model || !retryFailed)) return;
    shared_->entries[spec] = Entry{};
  }
  if (scene::isBuiltinSpec(spec)) {
    Entry e = load(spec);
    std::lock_guard lock(shared_->mutex);
    shared_->entries[spec] = std::move(e);
    return;
  }
  std::thread([shared = shared_, spec] {
    Entry e = load(spec);
    std::lock_guard lock(shared->mutex);
    shared->entries[spec] = std::move(e);
    shared->changed.notify_all();
  }).detach();
}

std::optional<ModelLoader::Entry> ModelLoader::get(const std::string& spec) const {
  std::lock_guard lock(shared_->mutex);
  const auto it = shared_->entries.find(spec);
  if (it == shared_->entries.end()) return std::nullopt;
  return it->second;
}

bool ModelLoader::wait(const std::string& spec, double timeoutSeconds) const {
  std::unique_lock lock(shared_->mutex);
  return shared_->changed.wait_for(lock, std::chrono::duration<double>(timeoutSeconds), [&] {
    const auto it = shared_->entries.find(spec);
    return it != shared_->entries.end() && it->second.done;
  });
}

}  // namespace arsurf::app
