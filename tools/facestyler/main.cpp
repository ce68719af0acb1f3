// facestyler: the command-line front end of the Face Styler engine.
#include "commands.h"
#include "core/error.h"
#include "core/filesystem_error.h"

#include <cstdio>
#include <vector>

namespace {

int runMain(int argc, char** argv) {
  using namespace facestyler;
  CLI::App app{"Face Styler: photographs -> animatable MPEG-4 talking head"};
  app.require_subcommand(1);
  cli::GlobalOptions global;
  app.add_option("--device", global.device,
                 "Vulkan device: index or part of its name (default: FACESTYLER_DEVICE, else the best GPU)");
  app.add_flag("--validate", global.validation, "Enable VK_LAYER_KHRONOS_validation and report its messages");

  const std::vector<cli::Command> commands{
      cli::addInfoCommand(app, global),      cli::addInitCommand(app, global),
      cli::addBakeCommand(app, global),      cli::addDemoCommand(app, global),
      cli::addBenchBakeCommand(app, global), cli::addPlayCommand(app, global),
      cli::addBenchCommand(app, global),     cli::addGenericHeadCommand(app, global),
      cli::addBenchRealCommand(app, global), cli::addExportCommand(app, global),
      cli::addSayCommand(app, global),       cli::addServeCommand(app, global),
      cli::addBatchCommand(app, global),
  };

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (const cli::Command& command : commands)
      if (command.sub->parsed()) {
        const int rc = command.run();
        if (rc == 0) cli::flushCacheNotes();
        return rc;
      }
  } catch (const Error& e) {
    std::fprintf(stderr, "facestyler: %s\n", e.what());
    return 1;
  } catch (const std::filesystem::filesystem_error& e) {
    std::fprintf(stderr, "facestyler: %s\n", facestyler::fileSystemError(e).what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "facestyler: unexpected error: %s\n", e.what());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return runMain(argc, argv);
  } catch (const std::exception& e) {  // setting up the command line itself failed
    std::fprintf(stderr, "facestyler: unexpected error: %s\n", e.what());
    return 1;
  } catch (...) {
    std::fprintf(stderr, "facestyler: unexpected error\n");
    return 1;
  }
}
