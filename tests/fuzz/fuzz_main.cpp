// One libFuzzer target per reader: FACESTYLER_FUZZ_PROPERTY names which
// (tests/fuzz/CMakeLists.txt builds fuzz_fap, fuzz_fsp, ...).
#include "properties.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const facestyler::fuzz::Property& property = facestyler::fuzz::property(FACESTYLER_FUZZ_PROPERTY);
  property.check({data, size});
  return 0;
}
