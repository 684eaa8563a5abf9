// The README cannot drift from the program: every example in it — a fenced block whose lines start with "$ " — is
// run as a user would type it (by /bin/sh, in a scratch folder, with the built `arsurf` first on PATH), and the lines
// it prints on standard output must be the lines the README shows under it, in order, all of them. In the README an
// ellipsis "…" stands for text that differs from run to run (wall-clock times, rates) and matches any text; every
// other character must be the same.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "cli_fixture.h"

using namespace arsurf::test::cli;  // CliTest, runArsurf, ... (cli_fixture.h)

namespace {

struct Example {
  int line = 0;              // of the command in README.md
  std::string command;       // after "$ "
  std::vector<std::string> expected;
};

std::vector<Example> readmeExamples() {
  std::ifstream in(std::string(ARSURF_SOURCE_DIR) + "/README.md");
  std::vector<Example> out;
  std::string text;
  bool inBlock = false, example = false;
  for (int n = 1; std::getline(in, text); ++n) {
    if (text.rfind("```", 0) == 0) {
      inBlock = !inBlock;
      example = false;
      continue;
    }
    if (!inBlock) continue;
    if (text.rfind("$ ", 0) == 0) {
      out.push_back({n, text.substr(2), {}});
      example = true;
    } else if (example) {
      out.back().expected.push_back(text);
    }
  }
  return out;
}

// The README's line as a pattern: itself, with "…" matching any text.
std::regex pattern(const std::string& line) {
  static const std::string special = R"(\^$.|?*+()[]{})";
  static const std::string ellipsis = "\xE2\x80\xA6";  // U+2026 in UTF-8
  std::string re;
  for (std::size_t k = 0; k < line.size();) {
    if (line.compare(k, ellipsis.size(), ellipsis) == 0) {
      re += ".*";
      k += ellipsis.size();
      continue;
    }
    if (special.find(line[k]) != std::string::npos) re += '\\';
    re += line[k++];
  }
  return std::regex(re);
}

std::vector<std::string> splitLines(const std::string& s) {
  std::vector<std::string> lines;
  std::istringstream in(s);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

TEST_F(CliTest, TheReadmesExamplesPrintWhatTheReadmeShows) {
  const std::vector<Example> examples = readmeExamples();
  ASSERT_GE(examples.size(), 6u) << "README.md's examples were not found";
  const std::string bin = fs::path(ARSURF_CLI_PATH).parent_path().string();
  for (const Example& e : examples) {
    SCOPED_TRACE("README.md:" + std::to_string(e.line) + ": $ " + e.command);
    const std::string first = e.command.substr(0, e.command.find(' '));
    const std::string tool = e.command.find("| parallel") != std::string::npos ? "parallel" : first;
    if (tool != "arsurf" &&
        std::system(("command -v " + tool + " >/dev/null 2>&1").c_str()) != 0) {
      std::printf("skipped README.md:%d: %s is not installed (scripts/install-deps installs it)\n", e.line,
                  tool.c_str());
      continue;
    }
    arsurf::test::RunOptions o;
    o.program = "/bin/sh";
    o.cwd = out_;
    o.timeoutSeconds = 600.0;  // the live walk takes minutes under the sanitizers
    const CliRun r = arsurf::test::runArsurf({"-c", "PATH='" + bin + "':\"$PATH\"; " + e.command}, log_, o);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const std::vector<std::string> got = splitLines(r.out);
    std::string diff;
    for (std::size_t k = 0; k < std::max(got.size(), e.expected.size()); ++k) {
      const std::string want = k < e.expected.size() ? e.expected[k] : "(nothing)";
      const std::string have = k < got.size() ? got[k] : "(nothing)";
      if (k >= e.expected.size() || k >= got.size() || !std::regex_match(have, pattern(want)))
        diff += "  README: " + want + "\n  prints: " + have + "\n";
    }
    EXPECT_TRUE(diff.empty()) << "the README shows other lines than the program prints:\n" << diff;
  }
}

}  // namespace
