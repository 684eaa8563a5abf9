// Unit tests of the file dialog's model (app/viewer/file_chooser.h), as the dialog drives it: what a folder lists
// for opening and for saving, going in and up, the paths names make, and the export format a name asks for.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "arsurf_test/data.h"
#include "viewer/file_chooser.h"

namespace arsurf::app {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> names(const FileChooser& c) {
  std::vector<std::string> out;
  for (const auto& e : c.entries()) out.push_back((e.folder ? "/" : "") + e.name);
  return out;
}

TEST(FileChooser, ListsFoldersFirstThenTheFilesThePurposeTakes) {
  const fs::path dir = test::scratchDir("file-chooser");
  fs::create_directories(dir / "scans");
  fs::create_directories(dir / ".hidden");
  for (const char* f : {"b.ply", "a.pcd", "notes.txt", "scene.glb", "view.png", "room.json", "Depth.TIFF", ".x.pcd"})
    std::ofstream(dir / f) << "x";
  FileChooser c;
  c.start(FileChooser::Purpose::Open, dir.string());
  EXPECT_TRUE(c.active());
  EXPECT_TRUE(c.error().empty()) << c.error();
  EXPECT_EQ(names(c), (std::vector<std::string>{"/scans", "Depth.TIFF", "a.pcd", "b.ply", "view.png"}));
  c.start(FileChooser::Purpose::Save, dir.string());
  EXPECT_EQ(names(c), (std::vector<std::string>{"/scans", "a.pcd", "b.ply", "room.json", "scene.glb", "view.png"}));
}

TEST(FileChooser, GoesIntoFoldersAndUpAndMakesPaths) {
  const fs::path dir = test::scratchDir("file-chooser-walk");
  fs::create_directories(dir / "scans" / "day1");
  std::ofstream(dir / "scans" / "a.pcd") << "x";
  FileChooser c;
  c.start(FileChooser::Purpose::Open, dir.string());
  ASSERT_TRUE(c.enter("scans"));
  EXPECT_EQ(fs::path(c.folder()), (dir / "scans").lexically_normal());
  EXPECT_EQ(names(c), (std::vector<std::string>{"/day1", "a.pcd"}));
  EXPECT_FALSE(c.enter("a.pcd")) << "a file is not a folder to go into";
  EXPECT_FALSE(c.enter("missing"));
  EXPECT_EQ(fs::path(c.path("a.pcd")), dir / "scans" / "a.pcd");
  EXPECT_EQ(c.path("/tmp/elsewhere.ply"), "/tmp/elsewhere.ply") << "a full path stands for itself";
  EXPECT_EQ(c.path("builtin:sphere"), "builtin:sphere");
  ASSERT_TRUE(c.enter(".."));
  EXPECT_EQ(fs::path(c.folder()), dir.lexically_normal());
  // A folder that is not there opens the working folder instead.
  c.start(FileChooser::Purpose::Open, (dir / "nowhere").string());
  EXPECT_EQ(fs::path(c.folder()), fs::current_path().lexically_normal());
}

TEST(FileChooser, AFolderOfManyFilesListsABoundedNumberAndSaysHowManyMore) {
  const fs::path dir = test::scratchDir("file-chooser-many");
  const std::size_t n = FileChooser::kMaxEntries + 25;
  for (std::size_t k = 0; k < n; ++k) {
    char name[32];
    std::snprintf(name, sizeof name, "f%zu.pcd", 100000 + k);
    std::ofstream(dir / name) << "x";
  }
  FileChooser c;
  c.start(FileChooser::Purpose::Open, dir.string());
  EXPECT_EQ(c.entries().size(), FileChooser::kMaxEntries);
  EXPECT_EQ(c.more(), 25u);
  EXPECT_EQ(c.entries().front().name, "f100000.pcd");
}

TEST(FileChooser, TheExportFormatIsTheNamesExtension) {
  EXPECT_EQ(exportFormat("room.ply"), "ply");
  EXPECT_EQ(exportFormat("Room.GLB"), "glb");
  EXPECT_EQ(exportFormat("a.b.json"), "json");
  EXPECT_EQ(exportFormat("shot.png"), "png");
  EXPECT_EQ(exportFormat("room"), "");
  EXPECT_EQ(exportFormat("room.obj"), "");
  EXPECT_EQ(exportFormat(".ply"), "") << "a hidden file's name, not an extension";
}

}  // namespace
}  // namespace arsurf::app
