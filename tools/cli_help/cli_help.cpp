#include "cli_help.h"

#include "core/version.h"

#include <algorithm>
#include <cstdio>

namespace facestyler::cli {

void addVersionFlag(CLI::App& app, const std::string& program) {
  app.set_version_flag("--version", program + " " + std::string(kVersion), "Print the version and exit");
}

namespace {

size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

// Every long and short name of the options of `app`, with their dashes.
std::vector<std::string> optionNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::Option* o : app.get_options()) {
    for (const std::string& n : o->get_lnames()) names.push_back("--" + n);
    for (const std::string& n : o->get_snames()) names.push_back("-" + n);
  }
  return names;
}

bool knownOption(const std::string& word, const std::vector<std::string>& names) {
  const std::string name = word.substr(0, word.find('='));
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::optional<std::string> nearestName(const std::string& typed, const std::vector<std::string>& names) {
  const size_t limit = std::max<size_t>(2, typed.size() / 3);
  std::optional<std::string> best;
  size_t bestDistance = limit + 1;
  for (const std::string& n : names) {
    const size_t d = editDistance(typed, n);
    if (d < bestDistance) {
      bestDistance = d;
      best = n;
    }
  }
  return best;
}

std::string suggestFor(const CLI::App& app, const std::vector<std::string>& args) {
  std::vector<std::string> subcommands;
  for (const CLI::App* s : app.get_subcommands([](const CLI::App*) { return true; }))
    subcommands.push_back(s->get_name());
  const CLI::App* sub = nullptr;
  std::vector<std::string> options = optionNames(app);
  std::string out;
  for (const std::string& word : args) {
    if (word == "--") break;
    if (word.size() > 1 && word[0] == '-') {
      if (word.size() > 2 && word[1] != '-') continue;  // -abc: short flags together, or a negative number
      const std::string name = word.substr(0, word.find('='));
      if (knownOption(name, options)) continue;
      if (const auto near = nearestName(name, options))
        out += "did you mean " + *near + " (not " + name + ")" + (sub ? " for " + sub->get_name() : "") + "?\n";
      continue;
    }
    if (!sub && !subcommands.empty()) {
      const auto it = std::find(subcommands.begin(), subcommands.end(), word);
      if (it != subcommands.end()) {
        sub = app.get_subcommand(word);
        const std::vector<std::string> more = optionNames(*sub);
        options.insert(options.end(), more.begin(), more.end());
      } else if (const auto near = nearestName(word, subcommands)) {
        out += "did you mean the subcommand " + *near + " (not " + word + ")?\n";
        return out;  // the rest of the line belongs to a subcommand not known
      }
    }
  }
  return out;
}

std::optional<int> parseOrExit(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    if (e.get_exit_code() != 0) {
      std::vector<std::string> args(argv + std::min(argc, 1), argv + argc);
      const std::string hint = suggestFor(app, args);
      if (!hint.empty()) std::fputs(hint.c_str(), stderr);
    }
    return code;
  }
}

}  // namespace facestyler::cli
