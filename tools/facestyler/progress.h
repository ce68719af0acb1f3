// A one-line progress bar on stderr when it is a terminal; silent otherwise.
#pragma once

#include <string>

namespace facestyler::cli {

class ProgressBar {
public:
  ProgressBar();
  ~ProgressBar();
  void update(const std::string& stage, double fraction);
  void finish();

private:
  bool enabled_;
  bool drawn_ = false;
};

}  // namespace facestyler::cli
