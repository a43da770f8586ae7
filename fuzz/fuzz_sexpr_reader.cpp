// Fuzz target: the s-expression reader, then the semantic passes and the
// renderer over whatever it read.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace setplay;
  fuzz::read_and_check(fuzz::as_text(data, size), InputFormat::sexpr, "fuzz.setplay");
  return 0;
}
