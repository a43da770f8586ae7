// JSON documents for the machine-readable outputs: the driver's (Json, to_text).
#pragma once

#include "setplay/driver/json.hpp"

namespace setplay::cli {

using driver::Json;
using driver::to_text;

}  // namespace setplay::cli
