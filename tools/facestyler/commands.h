// The facestyler subcommands. Each registers itself on the CLI11 app and
// returns the process exit code when run.
#pragma once

#include "head/generic_head.h"

#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace facestyler {
class Program;
}
namespace facestyler::gpu {
class Context;
struct ContextOptions;
}  // namespace facestyler::gpu

namespace facestyler::cli {

struct GlobalOptions {
  std::string device;       // --device: index or part of the name
  bool validation = false;  // --validate
};

// A registered subcommand and what runs it once parsed. Each command keeps its
// options in one struct (`XArgs`), made shared by its add function and bound
// by CLI11, then read by `run`.
struct Command {
  CLI::App* sub = nullptr;
  std::function<int()> run;
};

// The Vulkan context every GPU command makes: --device, --validate, notes to stderr.
gpu::ContextOptions contextOptions(const GlobalOptions& g);

// The program: its notes, its cache's notes and the guard round main (core/program.h).
Program& program();
// How to start the viewer from here: its path beside this program (installed) or in the
// build tree, else its bare name.
std::string viewerCommand();
// "facestyler: note: ..." on stderr.
void printNote(const std::string& note);
// A cache that could not be kept or read (never needed: the work is done
// again): said once a run, after the command succeeds, and not at all when it
// fails (its error is what matters then); program().run says it.
void cacheNote(const std::string& note);
// The MakeHuman head, through its cache (head/head_cache.h); notes to stderr.
GenericHead makeHumanHead();

// Exit code after a GPU command: 2 (and the messages on stderr) if the
// validation layer reported anything, else 0.
int validationExit(gpu::Context& ctx);

Command addInfoCommand(CLI::App& app, const GlobalOptions& global);
Command addInitCommand(CLI::App& app, const GlobalOptions& global);
Command addBakeCommand(CLI::App& app, const GlobalOptions& global);
Command addMakeCommand(CLI::App& app, const GlobalOptions& global);
Command addDemoCommand(CLI::App& app, const GlobalOptions& global);
Command addBenchBakeCommand(CLI::App& app, const GlobalOptions& global);
Command addPlayCommand(CLI::App& app, const GlobalOptions& global);
Command addBenchCommand(CLI::App& app, const GlobalOptions& global);
Command addGenericHeadCommand(CLI::App& app, const GlobalOptions& global);
Command addBenchRealCommand(CLI::App& app, const GlobalOptions& global);
Command addExportCommand(CLI::App& app, const GlobalOptions& global);
Command addWebCommand(CLI::App& app, const GlobalOptions& global);
Command addSayCommand(CLI::App& app, const GlobalOptions& global);
Command addServeCommand(CLI::App& app, const GlobalOptions& global);
Command addBatchCommand(CLI::App& app, const GlobalOptions& global);
Command addTrackCommand(CLI::App& app, const GlobalOptions& global);
Command addReenactCommand(CLI::App& app, const GlobalOptions& global);
Command addBenchReenactCommand(CLI::App& app, const GlobalOptions& global);

}  // namespace facestyler::cli
