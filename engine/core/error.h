// The typed error every engine stage reports. Set-up and file loading throw
// facestyler::Error; the tools catch it at the top and print its one line.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace facestyler {

enum class ErrorKind {
  Io,              // a file could not be opened, read, written or renamed
  Format,          // a file's contents are malformed
  Limit,           // an input is larger than the engine accepts
  InvalidInput,    // arguments or data that make no sense (degenerate points, ...)
  NoVulkan,        // no loader, no driver, or no usable device
  MissingFeature,  // a device lacks a Vulkan feature the engine needs
  Vulkan,          // a Vulkan call failed
  Validation,      // the validation layer reported a message
};

std::string_view toString(ErrorKind kind);

class Error : public std::runtime_error {
public:
  Error(ErrorKind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const noexcept { return kind_; }

private:
  ErrorKind kind_;
};

// Error about a named file: "<path>: <what>".
[[noreturn]] void throwFileError(ErrorKind kind, std::string_view path, std::string_view what);

}  // namespace facestyler
