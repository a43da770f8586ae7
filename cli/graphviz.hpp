// Running Graphviz `dot` for the verbs that render pictures. `dot` is an
// optional tool: its absence is a clear message, never a crash.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace setplay::cli {

// The path of `dot` found on PATH, or nothing.
std::optional<std::string> find_dot();

// `--dot-timeout`'s default: a few hundred steps take a second, so a minute
// means a drawing dot will not finish (docs/performance.md).
inline constexpr double kDefaultDotTimeout = 60;

struct DotRun {
  std::optional<std::string> output;  // the rendered bytes on success
  std::string error;                  // why not, otherwise
};

// `dot -T<format>` over `dot_text` (format: svg, png, ...). A `dot` still
// running after `timeout_seconds` (0: no limit) is killed, and the error says
// so.
DotRun run_dot(const std::string& dot_path, std::string_view dot_text, std::string_view format,
               double timeout_seconds = kDefaultDotTimeout);

inline constexpr std::string_view kDotMissing =
    "Graphviz `dot` is not installed (not found on PATH); install the `graphviz` package";

}  // namespace setplay::cli
