// `setplay` and its parameter declarations (docs/language.md §3), read once
// for both syntaxes against a form cursor (cursor.hpp).
#pragma once

#include <string>
#include <utility>

#include "../common/value_limits.hpp"
#include "read_steps.hpp"

namespace setplay::forms {

inline std::optional<bool> parse_boolean(std::string_view text) {
  if (text == "true") return true;
  if (text == "false") return false;
  return std::nullopt;
}

template <typename C>
std::optional<ir::Parameter> read_parameter(C& c) {
  ir::Parameter param;
  auto sink = c.attach(param.comments);
  auto head = c.head(Kind::parameter);
  if (!head) return std::nullopt;
  param.type = *named<ir::ParamType, 4>(*head);  // the head is a parameter form
  auto name = read_single(c, FormId::param_integer, param.range, [&](auto& args) {
    param.name_range = args.value_range();
    return args.name_value("a parameter name");
  });
  if (!name) return std::nullopt;
  param.name = std::move(*name);
  return param;
}

// At a form the caller found to be a setplay.
template <typename C>
std::optional<ir::Setplay> read_setplay(C& c) {
  ir::Setplay sp;
  [[maybe_unused]] auto spelling = c.spelling_scope(sp.spelling);  // first: the comments before the setplay count too
  auto sink = c.attach(sp.comments);
  std::size_t errors_before = c.error_count();
  typename C::Keywords args(c, FormId::setplay);
  if (!args.opened()) return std::nullopt;
  SourceRange list_range;
  bool bare = false;
  while (auto key = args.next()) {
    switch (*key) {
      case 0:
        sp.name_range = args.value_range();
        if (auto n = args.name_value()) sp.name = std::move(*n);
        break;
      case 1:
        sp.id = args.integer(fmt::format("the setplay {}", args.what()), 0, limits::kMaxId);
        break;
      case 2:
        sp.invertible_range = args.value_range();
        if (auto b = args.word(
                parse_boolean, [](Location at, std::string_view t) { return diag::bad_boolean(at, t); },
                "`true` or `false`")) {
          sp.invertible = *b;
        }
        break;
      case 3:
        if (auto v = args.version()) sp.version = std::move(*v);
        break;
      case 4:
        if (auto text = args.free_text()) sp.comment = std::move(*text);
        break;
      case 5:
        args.list(Kind::parameter, false, bare, list_range, append_read(sp.parameters, read_parameter<C>));
        break;
      case 6:
        if (auto players = args.player_list(true)) sp.players = std::move(*players);
        break;
      case 7:
        sp.abort_condition = args.condition();
        break;
      default:
        args.steps(append_read(sp.steps, read_step<C>));
    }
  }
  args.finish();
  sp.range = args.range();
  sp.has_errors = c.error_count() != errors_before;
  return sp;
}

}  // namespace setplay::forms
