#include "progress.h"

#include <algorithm>
#include <cstdio>
#include <unistd.h>

namespace facestyler::cli {

ProgressBar::ProgressBar() : enabled_(::isatty(STDERR_FILENO) != 0) {}
ProgressBar::~ProgressBar() { finish(); }

void ProgressBar::update(const std::string& stage, double fraction) {
  if (!enabled_) return;
  const int width = 30;
  const int filled = int(std::clamp(fraction, 0.0, 1.0) * width + 0.5);
  std::fprintf(stderr, "\r[%.*s%*s] %-10s %3d%%", filled, "##############################", width - filled, "",
               stage.c_str(), int(fraction * 100.0 + 0.5));
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (enabled_ && drawn_) std::fprintf(stderr, "\n");
  drawn_ = false;
}

}  // namespace facestyler::cli
