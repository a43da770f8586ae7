// The form cursor: what a construct reader (forms/read_*.hpp) needs of a
// syntax. The construct readers are templates over a cursor type; the
// s-expression reader (sexpr/cursor.hpp) and the XML reader (xml/cursor.hpp)
// each implement it, so that a construct is read by one piece of code and
// each syntax keeps only its syntax: tokens and recovery there, the DOM and
// its positions here. Dispatch is static: no virtual call per form.
//
// A cursor `C` stands at one form and provides:
//
//   auto attach(ir::Comments& c)   takes the comments pending before the form
//                                  into `c` and returns the guard that routes
//                                  later ones to `c` while the node is read
//   std::optional<std::string_view> head(Kind k)
//                                  the head if the form fits a position of
//                                  kind `k`; otherwise reports and skips it
//   std::optional<SourceRange> no_arguments()
//                                  reads a form that takes nothing
//   std::optional<SourceRange> items(Kind k, F item)
//                                  reads a form of positional items only,
//                                  calling item(C&) once per item
//   std::optional<SourceRange> positional(Kind k, n, expected, F item)
//                                  reads a form of exactly `n` items, calling
//                                  item(i, C&) for each; nothing when it has
//                                  fewer (`expected` names them) or more
//   Location head_loc()            where a form-level error points (after
//                                  the form was opened)
//   std::string form_name(h)       how a message names the form: `not`, `<not>`
//   std::string key_name(Key)      how it names a key: `:region`, `<region>`
//   std::string word_fix(w)        a suggested word as it is written in place
//   void report(Diagnostic)
//   C::Keywords                    the keyword arguments of the form (below)
//
// and C::Keywords, built in place as `typename C::Keywords args(c, FormId)`:
//
//   bool opened()                  false when the form could not be opened
//                                  (already reported)
//   std::optional<std::size_t> next()  the next key given, at its value
//   bool finish()                  reports missing required keys; true when
//                                  none is missing
//   SourceRange range()            the form's range, after finish()
//   bool seen(i), Location key_loc(i)
//   region(), player_list(), integer_value(), decimal(), object(),
//   kick_type()                    the value of the current key
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "setplay/diagnostics/diagnostic.hpp"
#include "setplay/ir/ir.hpp"
#include "setplay/syntax/forms.hpp"

namespace setplay::forms {

using syntax::FormId;
using syntax::Kind;

// The one of the `N` values of `Enum` that ir::name spells `text` (a team, a
// parameter type): the IR's spelling, read back.
template <typename Enum, std::size_t N>
std::optional<Enum> named(std::string_view text) {
  for (std::size_t i = 0; i < N; ++i) {
    if (ir::name(static_cast<Enum>(i)) == text) return static_cast<Enum>(i);
  }
  return std::nullopt;
}

// A word of a closed set (a play mode, a comparison operator): its value, or
// nothing after reporting `unknown` with the nearest spelling as a fix.
template <typename C, typename Parse, typename Suggest, typename Unknown>
auto closed_word(C& c, std::string_view text, Location at, Parse parse, Suggest suggest, Unknown unknown)
    -> decltype(parse(text)) {
  auto value = parse(text);
  if (!value) {
    auto d = unknown(at, text);
    if (auto near = suggest(text)) {
      d.message += fmt::format("; did you mean `{}`?", *near);
      d.fix(at, c.word_fix(*near));
    }
    c.report(std::move(d));
  }
  return value;
}

template <typename C>
std::optional<ir::PlayMode> play_mode_word(C& c, std::string_view text, Location at) {
  return closed_word(c, text, at, ir::parse_play_mode, ir::suggest_play_mode,
                     [](Location l, std::string_view t) { return diag::unknown_play_mode(l, t); });
}

template <typename C>
std::optional<ir::CompareOp> compare_op_word(C& c, std::string_view text, Location at) {
  return closed_word(c, text, at, ir::parse_compare_op, ir::suggest_compare_op,
                     [](Location l, std::string_view t) { return diag::unknown_comparison(l, t); });
}

// A form of one keyword (`(bpos :region R)`, `(playerRole :roleName N)`):
// the value `read(args)` gives for it, or nothing when the form is
// incomplete or the value bad (reported). `range` gets the form's range once
// the form is read.
template <typename C, typename Read>
auto read_single(C& c, FormId id, SourceRange& range, Read read)
    -> decltype(read(std::declval<typename C::Keywords&>())) {
  typename C::Keywords args(c, id);
  if (!args.opened()) return std::nullopt;
  decltype(read(args)) value;
  while (args.next()) value = read(args);
  const bool complete = args.finish();
  range = args.range();
  if (!complete) return std::nullopt;
  return value;
}

// The item reader of a list: reads one item with `read` (a construct reader
// such as `read_step<C>`, or a cursor member such as `&C::action`), appends
// it to `to` when it was read, and says whether it was.
template <typename T, typename Read>
auto append_read(std::vector<T>& to, Read read) {
  return [&to, read](auto& item) {
    auto value = std::invoke(read, item);
    const bool was_read = value.has_value();
    if (was_read) to.push_back(std::move(*value));
    return was_read;
  };
}

}  // namespace setplay::forms
