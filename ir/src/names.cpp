#include <array>

#include "setplay/ir/ir.hpp"

namespace setplay::ir {

std::string_view name(ParamType type) {
  constexpr std::array<std::string_view, 4> names = {"integer", "decimal", "ptVar", "regVar"};
  return names.at(static_cast<std::size_t>(type));
}

std::string_view name(Team team) {
  constexpr std::array<std::string_view, 3> names = {"our", "opp", "any"};
  return names.at(static_cast<std::size_t>(team));
}

namespace {
constexpr std::array<std::string_view, 3> kKickTypes = {"normal", "fast", "slow"};
}

std::string_view name(KickType type) { return kKickTypes.at(static_cast<std::size_t>(type)); }

std::optional<KickType> parse_kick_type(std::string_view text) {
  for (std::size_t i = 0; i < kKickTypes.size(); ++i) {
    if (kKickTypes[i] == text) return static_cast<KickType>(i);
  }
  return std::nullopt;
}

namespace {
constexpr std::array<std::string_view, 6> kCompareOps = {"<", "<=", "==", "!=", ">=", ">"};
}

std::string_view name(CompareOp op) { return kCompareOps.at(static_cast<std::size_t>(op)); }

std::optional<CompareOp> parse_compare_op(std::string_view text) {
  for (std::size_t i = 0; i < kCompareOps.size(); ++i) {
    if (kCompareOps[i] == text) return static_cast<CompareOp>(i);
  }
  return std::nullopt;
}

std::optional<std::string_view> suggest_compare_op(std::string_view text) {
  // Operators people write from other languages.
  struct Alias {
    std::string_view written, meant;
  };
  constexpr Alias kAliases[] = {{"=", "=="}, {"=<", "<="}, {"=>", ">="}, {"<>", "!="}, {"=!", "!="},
                                {"lt", "<"}, {"le", "<="}, {"eq", "=="}, {"ne", "!="}, {"ge", ">="},
                                {"gt", ">"}};
  for (const Alias& a : kAliases) {
    if (a.written == text) return a.meant;
  }
  return std::nullopt;
}

}  // namespace setplay::ir
