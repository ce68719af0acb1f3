// facestyler: the command-line front end of the Face Styler engine.
#include "cli_help.h"
#include "commands.h"
#include "core/program.h"

#include <vector>

namespace {

int runMain(int argc, char** argv) {
  using namespace facestyler;
  CLI::App app{"Face Styler: photographs -> animatable MPEG-4 talking head"};
  app.require_subcommand(1);
  cli::addVersionFlag(app, "facestyler");
  app.footer(
      "Examples:\n"
      "  facestyler demo                      the demo head, from the Grace Hopper portrait\n"
      "  facestyler make me.jpg -o me         your photograph to a head (me/head)\n"
      "  facestyler say \"Hello\" --head me/head -o hello.mp4\n"
      "Each subcommand's --help has its own examples.");
  cli::GlobalOptions global;
  app.add_option("--device", global.device,
                 "Vulkan device: index or part of its name (default: FACESTYLER_DEVICE, else the best GPU)");
  app.add_flag("--validate", global.validation, "Enable VK_LAYER_KHRONOS_validation and report its messages");

  const std::vector<cli::Command> commands{
      cli::addInfoCommand(app, global),        cli::addInitCommand(app, global),
      cli::addBakeCommand(app, global),        cli::addMakeCommand(app, global),
      cli::addDemoCommand(app, global),        cli::addBenchBakeCommand(app, global),
      cli::addPlayCommand(app, global),        cli::addBenchCommand(app, global),
      cli::addGenericHeadCommand(app, global), cli::addBenchRealCommand(app, global),
      cli::addExportCommand(app, global),      cli::addWebCommand(app, global),
      cli::addSayCommand(app, global),         cli::addServeCommand(app, global),
      cli::addBatchCommand(app, global),       cli::addTrackCommand(app, global),
      cli::addReenactCommand(app, global),     cli::addBenchReenactCommand(app, global),
  };

  if (const auto exit = cli::parseOrExit(app, argc, argv)) return *exit;
  for (const cli::Command& command : commands)
    if (command.sub->parsed()) return command.run();
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  facestyler::cli::program().deferNotes(true);  // said after the command succeeds; a failure says its error alone
  return facestyler::cli::program().run([&] { return runMain(argc, argv); });
}
