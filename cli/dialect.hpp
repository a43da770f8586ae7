// `--dialect libsetplay` of fmt, convert --to sexpr and decode (docs/compat.md):
// the option's value as writer options.
#pragma once

#include <iostream>
#include <optional>
#include <string>
#include <string_view>

#include "setplay/backends/sexpr_writer.hpp"

namespace setplay::cli {

inline constexpr const char* kDialectHelp =
    "`libsetplay`: s-expressions the original FC Portugal library loads (docs/compat.md)";

// Prints the usage error and returns nothing for an unknown dialect.
inline std::optional<SexprWriteOptions> sexpr_dialect(std::string_view verb, const std::string& dialect) {
  SexprWriteOptions options;
  if (dialect.empty()) return options;
  if (dialect != "libsetplay") {
    std::cerr << "setplaytool " << verb << ": error: unknown --dialect `" << dialect << "`: expected libsetplay\n";
    return std::nullopt;
  }
  options.libsetplay = true;
  return options;
}

}  // namespace setplay::cli
