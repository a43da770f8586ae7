// What `convert` and `encode` share with the drawing and model verbs:
// reading every input with the reader alone (semantic checks are `lint`'s
// job; formatting needs only a readable file) and merging them into one
// playbook.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "setplay/diagnostics/engine.hpp"
#include "setplay/diagnostics/source.hpp"
#include "setplay/frontend/read.hpp"

namespace setplay::driver {

struct Input {
  std::string path;  // as given, for messages and for writing back
  FileId file = kNoFile;
  InputFormat format = InputFormat::sexpr;
  ir::Playbook playbook;
};

struct Inputs {
  std::vector<Input> files;
  bool io_failed = false;  // a path could not be read
  // The input that is the file the caller means to write (`output` below):
  // then nothing was read.
  std::optional<std::string> output_is_input;
};

// Expands PATH... and loads each file in turn, up to the error cap, handing
// each loaded one to `read(path, file)`. False when a path could not be read.
// `output`, if given, is a file the caller will write: when it is one of the
// files PATH... stands for (input_that_is), nothing is loaded, that file is
// put in `*output_is_input`, and the result is false. So the paths are
// expanded once, for the check and for the reading.
bool each_loaded_file(const std::vector<std::string>& paths, SourceManager& sources, DiagnosticEngine& diagnostics,
                      const std::function<void(const std::string& path, FileId file)>& read,
                      const std::string& output = {}, std::optional<std::string>* output_is_input = nullptr);

// Expands PATH... (see expand_paths) and reads every file with `options`:
// its `format` forces the syntax instead of detecting it from each file's
// content; the other fields go to the reader as they are. `output`: see
// each_loaded_file.
Inputs read_inputs(const std::vector<std::string>& paths, SourceManager& sources, DiagnosticEngine& diagnostics,
                   const ReadOptions& options = {}, const std::string& output = {});

// The inputs' setplays as one playbook, in order (convert, encode). Comments
// after the last setplay of one file stand before the first setplay of the
// next, as they would in one file. The names a decoder invents for a stripped
// binary (`setplay0`) are numbered again by position in the result, avoiding
// every real name, so that two stripped inputs give a playbook that lints.
ir::Playbook merge(std::vector<Input>& inputs);

}  // namespace setplay::driver
