// Fault injection for the tests of the output code, off unless the test
// environment variable FACESTYLER_TEST_FAULT is set:
//   kill@N   the process SIGKILLs itself at the Nth fault point it reaches
//   fail@N   the Nth fault point throws an I/O error ("injected failure")
//   count    each fault point is printed to stderr ("fault point N: what file")
// Fault points sit between the steps of every durable write and of the
// output-set switch (core/output_set), so a test can stop a bake at each one.
#pragma once

#include <string_view>

namespace facestyler {

// KillOnly: a point past which the operation cannot fail any more (after a
// switch): fail@N there is counted and does nothing.
enum class FaultMode { KillOrFail, KillOnly };

void faultPoint(std::string_view what, std::string_view file, FaultMode mode = FaultMode::KillOrFail);

}  // namespace facestyler
