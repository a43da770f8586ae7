// The IR nodes both text readers (s-expression and XML) build from a form's
// head and its already-read arguments. The readers differ in how they find
// arguments and report their errors; what a head makes of them is decided
// once, here.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "setplay/ir/ir.hpp"

namespace setplay::assemble {

using ActionValue = decltype(ir::Action::value);
using ConditionValue = decltype(ir::Condition::value);

// An action without arguments (shoot, hold, …): any action row of the
// language table whose IR alternative is an empty struct, so a new one needs
// no code here. Nothing for any other head.
std::optional<ActionValue> plain_action(std::string_view head);
// pos, oline, clear, dribble: one region.
bool is_region_action(std::string_view head);
ActionValue region_action(std::string_view head, ir::Region region);
// mark, tackle: one player list.
bool is_players_action(std::string_view head);
ActionValue players_action(std::string_view head, ir::PlayerList players);
// bto, markl, attentionTo take exactly one of two targets: a region, or
// players (bto, markl) or an object (attentionTo). nullopt if none is given.
std::optional<ActionValue> targeted_action(std::string_view head, std::optional<ir::Region> region,
                                           std::optional<ir::PlayerList> players,
                                           std::optional<ir::Object> object, std::optional<ir::KickType> type);

// true, false.
bool is_constant_condition(std::string_view head);
ConditionValue constant_condition(std::string_view head);
// and, or (at least one operand), not (exactly one).
bool is_logical_condition(std::string_view head);
ConditionValue logical_condition(std::string_view head, std::vector<ir::Condition> operands);
// time, our_goals, opp_goals, goal_diff.
bool is_comparison_condition(std::string_view head);
ConditionValue comparison_condition(std::string_view head, ir::Comparison comparison);
// bowner, canShoot, nearOffsideLine: one player list.
bool is_players_condition(std::string_view head);
ConditionValue players_condition(std::string_view head, ir::PlayerList players);

}  // namespace setplay::assemble
