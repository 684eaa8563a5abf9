// The command line's shared pieces: how a command joins it, the detection options every detecting command takes,
// and the checks CLI11 does not make. Each command lives in its own file (app/*_command.cpp) and registers itself
// with an add…Command function; main.cpp only lists them and dispatches.
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>

#include "commands.h"

namespace arsurf::app::cli {

// A command of the command line: its subcommand (null for the viewer, which runs when no command is given) and
// what runs when it was parsed. `run` first checks what parsing could not (ranges, text forms: a usage error, exit
// 2), then runs the command (exit 0 or 1).
struct Command {
  CLI::App* subcommand = nullptr;
  std::function<int()> run;
};

Command addViewerCommand(CLI::App& app);  // no command: the viewer (viewer_command.cpp)
Command addDetectCommand(CLI::App& app);
Command addEvalCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addPlaceCommand(CLI::App& app);
Command addPathCommand(CLI::App& app);
Command addLiveCommand(CLI::App& app);

// The detection options' text forms, turned into parameters by applyDetectArgs once parsing is done.
struct DetectArgs {
  std::map<std::string, std::string> texts;  // option → text, for the table's words and vectors (--up)
  std::string intrinsics;
};

// INPUT, the detector's parameters and the RGB-D options, on `cmd`. With `inputs`, INPUT takes many values, into
// it (`arsurf detect a.pcd b.pcd`); else one, into o.input.
void addDetectOptions(CLI::App& cmd, DetectOptions& o, DetectArgs& args,
                      const char* inputHelp = "cloud (.pcd .ply), depth image (.png .tif .tiff .pgm) or builtin:NAME",
                      std::vector<std::string>* inputs = nullptr);

// Applies the text forms of the detection options and validates the parameters; the message for the user (naming
// the option to change), or nothing when all is well.
std::optional<std::string> applyDetectArgs(const DetectArgs& args, DetectOptions& o);

// --width/--height of a picture: each in min..16384 pixels, and 2^25 pixels in all (core::limits).
std::optional<std::string> sizeError(int width, int height, int min);

// The footer listing the built-in scenes and the exit codes.
std::string builtinList();

// The command `word` (the first argument, which is no command) is most likely a mistyping of: within two letters
// of one, and not a name an input could have (a built-in scene, a path, a file that exists); none otherwise.
std::optional<std::string> mistypedCommand(const CLI::App& app, const std::string& word);

// Every number option of `cmd` and its subcommands refuses what its type would silently take: NaN and infinities
// for the real ones, a minus sign for the unsigned ones.
void refuseSilentNumbers(CLI::App& cmd);

// Prints "arsurf: error: <message>" to stderr and returns 2 (a usage error).
int usage(const std::string& message);

}  // namespace arsurf::app::cli
