// The kind (and message) of the facestyler::Error `f` throws; a test failure
// when it throws none.
#pragma once

#include "core/error.h"

#include <gtest/gtest.h>

#include <functional>
#include <string>

inline facestyler::ErrorKind errorKindOf(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const facestyler::Error& e) {
    if (message) *message = e.what();
    return e.kind();
  }
  ADD_FAILURE() << "expected an Error";
  return facestyler::ErrorKind::Vulkan;
}
