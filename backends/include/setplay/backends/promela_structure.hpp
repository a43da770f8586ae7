// Properties the team's Promela model satisfies by its structure, proved
// without a search (docs/verification.md, "Proofs from the structure"): a
// setplay whose step graph has no cycle cannot make progress for ever
// (termination), and one where every step a robot can wait in has an
// abortTime cannot wait past it (bounded_leaving). Each is an argument about
// every run of the model and of the engines, so `verify` reports it as
// proved without handing the property to pan; `verify --structure off`
// searches it instead, and the tests check that both agree.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "setplay/backends/promela_writer.hpp"
#include "setplay/ir/ir.hpp"

namespace setplay {

// Why `property` holds in every run of the model of `setplay` with
// `options`, or nullopt when its structure does not decide it (pan must).
std::optional<std::string> promela_structural_proof(const ir::Setplay& setplay, const PromelaOptions& options,
                                                    std::string_view property);

// The setplay without its listeners: the :players entries that lead no step
// and that no directive names. In the model a listener says nothing (only a
// step's lead has an outbox) and has no directive to keep, so no other
// robot and no flag of `directive_safety` depends on it: that property holds
// in the model with them exactly when in the model without them
// (docs/verification.md, "Listeners"). `removed`: how many were left out.
ir::Setplay promela_without_listeners(const ir::Setplay& setplay, std::size_t& removed);

}  // namespace setplay
