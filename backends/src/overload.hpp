// `Overload` for the backends: the one definition lives beside ir::visit.
#pragma once

#include "setplay/ir/visit.hpp"

namespace setplay {

using ir::Overload;

}  // namespace setplay
