// arsurf: the command line, parsed with CLI11. Without a command it opens the viewer (viewer_command.cpp); the
// commands detect, eval, render, place, path and live each live in their own file (*_command.cpp), registered
// below. This file only lists them, parses, and turns what escapes a command into an "arsurf: error:".
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "arsurf/core/memory.h"
#include "cli/command_line.h"

namespace {

namespace cli = arsurf::app::cli;

int runCommandLine(int argc, char** argv) {
  CLI::App app{"arsurf — finds the planar and curved surfaces of the real world in 3-D point clouds.", "arsurf"};
  app.set_version_flag("--version", std::string(ARSURF_VERSION));
  app.require_subcommand(0, 1);
  const cli::Command viewer = cli::addViewerCommand(app);
  app.footer(cli::builtinList());
  const std::vector<cli::Command> commands = {cli::addDetectCommand(app), cli::addEvalCommand(app),
                                              cli::addRenderCommand(app), cli::addPlaceCommand(app),
                                              cli::addPathCommand(app),   cli::addLiveCommand(app)};
  cli::refuseSilentNumbers(app);
  if (argc > 1)
    if (const auto command = cli::mistypedCommand(app, argv[1]))
      return cli::usage("'" + std::string(argv[1]) + "' is not a command; did you mean '" + *command +
                        "'? (arsurf --help lists them)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "arsurf: error: %s\nRun 'arsurf --help' (or 'arsurf COMMAND --help') for usage.\n", e.what());
    return arsurf::app::kExitUsage;
  }
  for (const cli::Command& c : commands)
    if (c.subcommand->parsed()) return c.run();
  return viewer.run();
}

}  // namespace

// Every exception that escapes a command — out of memory above all, or one from a library that its caller did not
// expect — is an "arsurf: error:" and exit 1, never an abort. The commands catch what they can name (the file,
// the stage) themselves; this is the last net.
int main(int argc, char** argv) {
  arsurf::core::keepFreedMemory();
  try {
    return runCommandLine(argc, argv);
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "arsurf: error: out of memory (the input asks for more than this machine can give)\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "arsurf: error: %s\n", e.what());
  } catch (...) {
    std::fprintf(stderr, "arsurf: error: an unknown exception stopped the run\n");
  }
  return 1;
}
