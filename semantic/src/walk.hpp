// A read-only traversal of one setplay for the passes: override the hooks you
// need. It tells each hook where it is (which step, which transition, what
// kind of use a player reference is).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <set>
#include <string_view>
#include <unordered_set>
#include <utility>
#include <vector>
#include <string>

#include "setplay/ir/ir.hpp"
#include "setplay/ir/visit.hpp"

namespace setplay::sema {

// How a player reference is used.
enum class PlayerUse {
  declaration,  // in `:players`
  participant,  // in `:participants`
  lead,         // `:leadPlayer`
  directive,    // `(do :players ...)`
  condition,    // inside a condition
  argument,     // an action's or point's argument (`bto :players`, `pt :player`, ...)
};

class Walker {
 public:
  virtual ~Walker() = default;
  void walk(const ir::Setplay& setplay);  // walk_setplay, then walk_step of every step
  // The same in parts, for the one traversal of the steps that all passes
  // share (check.cpp): the setplay's `:players` and `:abortCond`, then one
  // step at a time (a step the reader marked `has_errors` is skipped).
  void walk_setplay(const ir::Setplay& setplay);
  void walk_step(const ir::Step& step);

 protected:
  virtual void on_player(const ir::PlayerRef&, PlayerUse) {}
  // `slot`: the kind of value the reference stands for where it is.
  virtual void on_param(const ir::ParamRef&, ir::ParamType /*slot*/) {}
  virtual void on_point(const ir::Point&) {}
  virtual void on_region(const ir::Region&) {}
  virtual void on_condition(const ir::Condition&) {}
  virtual void on_action(const ir::Action&) {}
  virtual void on_directive(const ir::Directive&) {}

  const ir::Setplay* setplay_ = nullptr;
  const ir::Step* step_ = nullptr;              // null outside steps (abortCond)
  const ir::Transition* transition_ = nullptr;  // null outside transitions
  bool in_step_condition_ = false;              // inside a step's own `:condition`

 private:
  void players(const ir::PlayerList& list, PlayerUse use);
  void decimal(const ir::DecimalValue& value);
  void integer(const ir::IntegerValue& value);
  void point(const ir::Point& p);
  void region(const ir::Region& r);
  void condition(const ir::Condition& c);
  void action(const ir::Action& a);
  void directives(const std::optional<ir::DirectiveList>& list);
  void transition(const ir::Transition& t);
  void step(const ir::Step& s);

};

// For std::visit over the IR's variants (defined beside ir::visit).
using ir::Overload;

}  // namespace setplay::sema

namespace setplay::sema {

// Whether a fixed-player reference stands for any player (`:number 0`).
bool is_wildcard(const ir::PlayerRef& p);
// "shooter", "our player 6"
std::string describe(const ir::PlayerRef& p);
// A set of players, looked up in constant time: a step's participants, a
// setplay's `:players`. Two references are the same player when they name the
// same role or the same fixed player (a bare `6` is our player 6). Scanning
// the list per reference made the participants pass quadratic (20,000 roles:
// 8 s in Debug). A few players (a step's participants, usually) are kept in
// place and scanned, with no allocation: one hash set per step was a third of
// the checks' time at 100,000 steps.
class PlayerSet {
 public:
  explicit PlayerSet(const std::vector<ir::PlayerRef>& players);
  template <typename Range, typename Get>
  PlayerSet(const Range& items, Get get) {
    for (const auto& item : items) add(get(item));
  }
  bool contains(const ir::PlayerRef& p) const;
  bool contains_role(std::string_view name) const;

 private:
  static constexpr std::size_t kInPlace = 4;
  struct Hashed {
    std::unordered_set<std::string_view> roles;  // views into the IR, which outlives the set
    std::set<std::pair<ir::Team, std::int64_t>> fixed;
  };
  void add(const ir::PlayerRef& p);
  void hash(const ir::PlayerRef& p);
  std::array<const ir::PlayerRef*, kInPlace> in_place_{};  // the first kInPlace, while there are no more
  std::size_t count_ = 0;
  std::unique_ptr<Hashed> hashed_;  // all of them, once there are more than kInPlace
};
// Whether `p` names a role that `:players` (`declared`) does not declare
// (reported by the declarations pass; later passes skip such references).
bool undeclared_role(const PlayerSet& declared, const ir::PlayerRef& p);
// A literal number, or nothing for a parameter.
std::optional<double> literal(const ir::DecimalValue& v);

}  // namespace setplay::sema

namespace setplay::sema {

// Step id -> position in `Setplay::steps`, built with one allocation: a
// direct table when ids are dense (the usual 0, 1, 2, ...), else a sorted
// list. Keeps the passes linear and light on the allocator for 100,000 steps.
class StepIndex {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);
  explicit StepIndex(const ir::Setplay& sp);
  std::size_t find(std::int64_t id) const;  // the first step with `id`, or npos
  bool contains(std::int64_t id) const { return find(id) != npos; }

 private:
  std::vector<std::uint32_t> direct_;  // by id; UINT32_MAX = none
  std::vector<std::pair<std::int64_t, std::uint32_t>> sorted_;
};

}  // namespace setplay::sema
