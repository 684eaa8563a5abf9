// The file dialog's model (file_chooser.h).
#include "file_chooser.h"

#include <algorithm>
#include <filesystem>

#include "arsurf/io/cloud_io.h"

namespace arsurf::app {
namespace fs = std::filesystem;
std::string exportFormat(std::string_view fileName) {
  const std::string ext = io::lowerExtension(fileName);
  for (const char* f : {".ply", ".pcd", ".json", ".glb", ".png"})
    if (ext == f) return ext.substr(1);
  return {};
}

bool FileChooser::takes(Purpose purpose, std::string_view fileName) {
  if (purpose == Purpose::Save) return !exportFormat(fileName).empty();
  const std::string ext = io::lowerExtension(fileName);
  for (const char* f : {".pcd", ".ply", ".png", ".tif", ".tiff", ".pgm"})
    if (ext == f) return true;
  return false;
}

void FileChooser::start(Purpose purpose, const std::string& folder) {
  purpose_ = purpose;
  active_ = true;
  std::error_code ec;
  fs::path f = folder.empty() ? fs::current_path(ec) : fs::path(folder);
  if (!fs::is_directory(f, ec)) f = fs::current_path(ec);
  folder_ = fs::absolute(f, ec).lexically_normal().string();
  list();
}

bool FileChooser::enter(const std::string& name) {
  fs::path next = name == ".." ? fs::path(folder_).parent_path() : fs::path(folder_) / name;
  std::error_code ec;
  if (next.empty() || !fs::is_directory(next, ec)) return false;
  folder_ = next.lexically_normal().string();
  list();
  return true;
}

std::string FileChooser::path(const std::string& name) const {
  if (name.rfind("builtin:", 0) == 0) return name;  // a built-in scene, as the Open panel takes it
  const fs::path n(name);
  if (n.is_absolute() || n.has_parent_path()) return n.string();
  return (fs::path(folder_) / n).string();
}

void FileChooser::list() {
  entries_.clear();
  more_ = 0;
  error_.clear();
  std::error_code ec;
  std::vector<Entry> all;
  for (fs::directory_iterator it(folder_, fs::directory_options::skip_permission_denied, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.empty() || name[0] == '.') continue;  // hidden files, as file dialogs do
    std::error_code typeEc;
    const bool folder = it->is_directory(typeEc);
    if (folder || takes(purpose_, name)) all.push_back({name, folder});
  }
  if (ec) error_ = folder_ + ": " + ec.message();
  std::sort(all.begin(), all.end(), [](const Entry& a, const Entry& b) {
    return a.folder != b.folder ? a.folder : a.name < b.name;
  });
  if (all.size() > kMaxEntries) more_ = all.size() - kMaxEntries, all.resize(kMaxEntries);
  entries_ = std::move(all);
}

}  // namespace arsurf::app
