// What `graph` and `render` share: read and check the inputs (a drawing of a
// setplay with errors would mislead, so errors stop it), keep the setplay
// `--setplay` names, and write the result to a file (atomically) or stdout.
#pragma once

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "common.hpp"
#include "setplay/backends/dot_writer.hpp"
#include "setplay/driver/convert.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay::cli {

struct DrawingInput {
  ir::Playbook playbook;  // the setplays of every input, in order
  std::string title;      // for page titles: the setplay's name, or the file's and how many setplays
  SourceManager sources;  // what was read, for diagnostics about the drawing
  std::vector<FileId> files;  // the file of each setplay of `playbook`
};

// graph's and render's --help.
inline constexpr std::string_view kDrawingExitCodes =
    "  0  success\n"
    "  1  errors in the input, or no setplay named as --setplay says\n"
    "  2  usage error, or a file that cannot be read or written\n"
    "  3  internal error, or `dot` failed or took longer than --dot-timeout\n";

// --dot-timeout SECONDS (graph --render, render's HTML page): how long `dot`
// may run. check_dot_timeout refuses a negative or non-finite value (exit 2)
// and returns -1 otherwise.
void add_dot_timeout_option(po::options_description& options, double& seconds);
int check_dot_timeout(std::string_view verb, double seconds);

// Returns an exit code to stop with, or -1 with `input` filled. `output`: the
// file the verb will write, refused when it is an input (output_is_input).
int load_for_drawing(std::string_view verb, const CommonOptions& common, const std::string& setplay_name,
                     DrawingInput& input, const std::string& output = {});

// load_for_drawing and write_dot in one pass (graph without --render): each
// setplay is checked and drawn as it is read, with the same diagnostics and
// the same text, handed to `sink` piece by piece. Returns an exit code to
// stop with (then what `sink` was given is to be thrown away), or -1 when
// the drawing is whole.
int draw_each(std::string_view verb, const CommonOptions& common, const std::string& setplay_name,
              const std::string& output, const std::function<void(std::string_view)>& sink);

// The graph facts of every setplay, for write_dot (driver/convert.hpp).
using driver::dot_options_for;

// `-` or empty: stdout. Otherwise the file is replaced atomically. Returns an
// exit code.
int write_output(std::string_view verb, const std::string& path, std::string_view content);

}  // namespace setplay::cli
