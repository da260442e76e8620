// libFuzzer entry: parser + decoder + encoder + capabilities (see fuzz_one.hpp for the input layout).
#include "fuzz_one.hpp"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (!qorient_test::fuzz_one(data, size)) std::abort();
  return 0;
}
