// The corpus of bad inputs (tests/corpus/, written by make_corpus.py), walked the same way by every test that runs
// it: the command line's and the viewer's.
#pragma once

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace arsurf::test {

struct CorpusCase {
  std::string kind;              // pcd, ply, depth, gltf
  std::filesystem::path input;   // the file arsurf is given
  std::string word;              // refused cases: a word the error message must hold (after the last "--")
  bool accepted = false;         // a legitimate file that must be read (tests/corpus/accepted/<kind>/)
};

namespace detail {

// A case folder's input: input.EXT (a model), or input_depth.EXT (a depth image in PCL's grabber layout, beside
// input_rgb.EXT and input_intrinsics.xml, which the reader finds by their names).
inline std::filesystem::path folderInput(const std::filesystem::path& dir) {
  for (const auto& f : std::filesystem::directory_iterator(dir)) {
    const std::string stem = f.path().stem().string();
    if (stem == "input" || stem == "input_depth") return f.path();
  }
  return dir / "input-not-found";
}

inline void addCases(std::vector<CorpusCase>& out, const std::filesystem::path& dir, const std::string& kind,
                     bool accepted) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    const bool folder = e.is_directory();
    const std::string stem = folder ? name : e.path().stem().string();
    CorpusCase c{kind, folder ? folderInput(e.path()) : e.path(), "", accepted};
    if (!accepted) {
      const auto at = stem.rfind("--");
      if (at == std::string::npos) continue;
      c.word = stem.substr(at + 2);
    }
    out.push_back(std::move(c));
  }
}

}  // namespace detail

// Whether `message` says the case's word (case-insensitive) other than in the case's own path: the path holds the
// word too ("points_lie--POINTS.pcd"), so a message that only named the file would pass a plain search.
inline bool saysWord(std::string message, const CorpusCase& c) {
  for (const std::filesystem::path& p : {c.input, c.input.parent_path()}) {
    if (p.filename().string().find("--") == std::string::npos) continue;
    for (std::size_t at; (at = message.find(p.string())) != std::string::npos;) message.erase(at, p.string().size());
  }
  std::string word = c.word;
  for (std::string* t : {&message, &word})
    for (char& ch : *t) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return message.find(word) != std::string::npos;
}

// Every case under `root`: a file tests/corpus/<kind>/NAME--word.ext, or a folder tests/corpus/<kind>/NAME--word/
// holding the input (input*) and the files it names; then the legitimate files of tests/corpus/accepted/<kind>/.
// In name order, so that a failure is found at the same place every run.
inline std::vector<CorpusCase> corpusCases(const std::filesystem::path& root) {
  std::vector<CorpusCase> out;
  for (const std::string kind : {"pcd", "ply", "depth", "gltf"}) {
    detail::addCases(out, root / kind, kind, false);
    detail::addCases(out, root / "accepted" / kind, kind, true);
  }
  std::sort(out.begin(), out.end(), [](const CorpusCase& a, const CorpusCase& b) { return a.input < b.input; });
  return out;
}

}  // namespace arsurf::test
