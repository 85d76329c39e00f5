// libFuzzer's entry point for one reader of fuzz_readers.h, chosen when the
// target is built (GRAB_TAMP_FUZZ_READER): test/fuzz/CMakeLists.txt.
#include <cstddef>
#include <cstdint>

#include "fuzz_readers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  grab_tamp::fuzz::GRAB_TAMP_FUZZ_READER(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
