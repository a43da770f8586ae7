// The driver's input reading (setplay/driver/inputs.hpp) under the names the
// verbs use, and the usage checks every reading verb shares.
#pragma once

#include <string_view>

#include "common.hpp"
#include "setplay/driver/convert.hpp"
#include "setplay/driver/inputs.hpp"

namespace setplay::cli {

using driver::Input;
using driver::Inputs;
using driver::merge;
using driver::read_inputs;

// Checks --color and that there is an input; prints the usage error and
// returns an exit code, or -1 when all is well.
int check_common_usage(std::string_view verb, const CommonOptions& common);

// The exit code a driver call that did not succeed stops with, or -1.
int exit_code_of(driver::Outcome outcome);

}  // namespace setplay::cli
