#include "inputs.hpp"

#include <iostream>

namespace setplay::cli {

int check_common_usage(std::string_view verb, const CommonOptions& common) {
  if (common.color != "auto" && common.color != "always" && common.color != "never") {
    std::cerr << "setplaytool " << verb << ": error: --color must be auto, always or never\n";
    return kUsageOrIo;
  }
  if (common.paths.empty()) {
    std::cerr << "setplaytool " << verb << ": error: no input: give a file, a directory or `-`\n";
    return kUsageOrIo;
  }
  return -1;
}

int exit_code_of(driver::Outcome outcome) {
  switch (outcome) {
    case driver::Outcome::ok: return -1;
    case driver::Outcome::input_errors: return kInputErrors;
    case driver::Outcome::io_failed:
    case driver::Outcome::binary_input:
    case driver::Outcome::output_is_input: return kUsageOrIo;
  }
  return kInternal;
}

}  // namespace setplay::cli
