// The viewer's file dialog without its drawing (panels/file_dialog.cpp draws it): a folder's entries, folders
// first, then the files a purpose takes (clouds to open, exports to write over), sorted by name; going into a
// folder and up; the path a name makes. ImGui-free, so tests drive it as the dialog does.
//
// Dear ImGui has no file dialog, and no Debian package gives one that draws inside an ImGui frame (a native dialog
// would need a toolkit and a display this product must run without), so this one is the product's own.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace arsurf::app {

class FileChooser {
 public:
  enum class Purpose { Open, Save };
  struct Entry {
    std::string name;
    bool folder = false;
  };
  // A folder of more entries lists the first kMaxEntries by name, and says how many more there are: a listing that
  // the dialog redraws every frame stays small.
  static constexpr std::size_t kMaxEntries = 2000;

  // Opens the dialog on `folder` (made absolute; the working folder when empty or not a folder).
  void start(Purpose purpose, const std::string& folder);
  void close() { active_ = false; }
  bool active() const { return active_; }
  Purpose purpose() const { return purpose_; }

  const std::string& folder() const { return folder_; }
  const std::vector<Entry>& entries() const { return entries_; }
  std::size_t more() const { return more_; }        // entries past kMaxEntries
  const std::string& error() const { return error_; }  // why the folder could not be listed; empty when it was

  // Goes into the entry `name` of the folder, or to the parent for "..". False (and nothing changes) when it is no
  // folder.
  bool enter(const std::string& name);
  // Lists the folder again (after a file was written into it).
  void refresh() { list(); }

  // folder/name; an absolute `name` (or one with a folder part), or a built-in scene's builtin:NAME, stands for
  // itself.
  std::string path(const std::string& name) const;

  // What the purpose takes: Open lists clouds and depth images, Save the formats the viewer exports.
  static bool takes(Purpose purpose, std::string_view fileName);

 private:
  void list();

  bool active_ = false;
  Purpose purpose_ = Purpose::Open;
  std::string folder_;
  std::vector<Entry> entries_;
  std::size_t more_ = 0;
  std::string error_;
};

// The export format a file name asks for, by its extension ("ply", "pcd", "json", "glb", "png"); empty when it
// names none of them.
std::string exportFormat(std::string_view fileName);

}  // namespace arsurf::app
