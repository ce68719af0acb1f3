// What the three programs (facestyler, the viewer, the editor) share on their
// command lines: --version, and a parse that answers a mistyped option or
// subcommand with the nearest one.
#pragma once

#include <CLI/CLI.hpp>

#include <optional>
#include <string>
#include <vector>

namespace facestyler::cli {

// --version prints "<program> <version>" (core/version.h) and exits 0.
void addVersionFlag(CLI::App& app, const std::string& program);

// The nearest of `names` to `typed` (edit distance, at most a third of its
// length and at least 2), or none.
std::optional<std::string> nearestName(const std::string& typed, const std::vector<std::string>& names);

// "did you mean ...?" for the words of argv that `app` (and the subcommand
// argv selects) does not know; empty when there is nothing to suggest.
std::string suggestFor(const CLI::App& app, const std::vector<std::string>& args);

// app.parse(argc, argv); on a parse error (not --help or --version) also the
// suggestion. Returns the exit code to leave with, or none when parsed.
std::optional<int> parseOrExit(CLI::App& app, int argc, char** argv);

}  // namespace facestyler::cli
