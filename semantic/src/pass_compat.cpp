// `--compat libsetplay`: what the original library cannot load (docs/language.md §12).
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "context.hpp"
#include "setplay/semantic/check.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

class ConstructChecker : public Walker {
 public:
  explicit ConstructChecker(const Context& cx) : cx_(cx) {}

 private:
  void on_action(const ir::Action& a) override {
    if (std::holds_alternative<ir::ActClear>(a.value)) cx_.report(diag::compat_clear(cx_.at(a.range)));
  }
  void on_condition(const ir::Condition& c) override {
    if (std::holds_alternative<ir::CondTrue>(c.value)) cx_.report(diag::compat_constant_condition(cx_.at(c.range), "true"));
    if (std::holds_alternative<ir::CondFalse>(c.value)) cx_.report(diag::compat_constant_condition(cx_.at(c.range), "false"));
  }
  const Context& cx_;
};

}  // namespace

void check_compat(const Context& cx, const ir::Setplay& sp) {
  if (!sp.id) cx.report(diag::compat_missing_id(cx.at(sp.name_range)));

  std::size_t comments = 0;
  const ir::SpellingNote* first_comment = nullptr;
  for (const ir::SpellingNote& note : sp.spelling) {
    switch (note.kind) {
      case ir::SpellingNote::Kind::key_out_of_order:
        cx.report(diag::compat_key_order(cx.at(note.range), note.form));
        break;
      case ir::SpellingNote::Kind::list_omitted:
        // The library reads a single player or action bare, but these four
        // lists only as `(list ...)` (checked with tools/libsetplay-oracle).
        if (note.form == ":directives" || note.form == ":participants" || note.form == ":transitions" ||
            note.form == ":parameters") {
          cx.report(diag::compat_list_omitted(cx.at(note.range)));
        }
        break;
      case ir::SpellingNote::Kind::line_comment:
        if (comments++ == 0) first_comment = &note;
        break;
      case ir::SpellingNote::Kind::space_before_paren:
        cx.report(diag::compat_space_before_paren(cx.at(note.range)));
        break;
      case ir::SpellingNote::Kind::space_after_paren:
        cx.report(diag::compat_space_after_paren(cx.at(note.range)));
        break;
      case ir::SpellingNote::Kind::line_join:
        cx.report(diag::compat_line_join(cx.at(note.range), note.form));
        break;
      case ir::SpellingNote::Kind::version_line_end:
        cx.report(diag::compat_version_line_end(cx.at(note.range), sp.version.value_or("")));
        break;
      case ir::SpellingNote::Kind::region_close_space:
        cx.report(diag::compat_region_close_space(cx.at(note.range), note.form));
        break;
      case ir::SpellingNote::Kind::plus_sign:
        cx.report(diag::compat_plus_sign(cx.at(note.range), note.form));
        break;
      case ir::SpellingNote::Kind::unsigned_spelling:
        cx.report(diag::compat_unsigned_spelling(cx.at(note.range), note.form));
        break;
    }
  }
  // Comments before the setplay belong to it, but the reader notes only those inside.
  if (first_comment == nullptr && !sp.comments.empty()) {
    cx.report(diag::compat_line_comment(cx.at({sp.range.begin, sp.range.begin + 1}))
                  .note(Location{}, fmt::format("{} comment line(s) stand before setplay `{}`", sp.comments.size(), sp.name)));
  } else if (first_comment != nullptr) {
    comments += sp.comments.size();
    auto d = diag::compat_line_comment(cx.at(first_comment->range));
    if (comments > 1) d.note(Location{}, fmt::format("{} more comments in setplay `{}`", comments - 1, sp.name));
    cx.report(std::move(d));
  }

  // The library matches a bare name against role names by prefix.
  std::vector<const ir::RoleRef*> roles;
  for (const auto& p : sp.players.items) {
    if (const auto* r = std::get_if<ir::RoleRef>(&p.value)) roles.push_back(r);
  }
  for (const auto* a : roles) {
    for (const auto* b : roles) {
      if (a != b && a->name.size() < b->name.size() && b->name.compare(0, a->name.size(), a->name) == 0) {
        cx.report(diag::compat_role_prefix(cx.at(a->range), a->name, b->name).note(cx.at(b->range), "declared here"));
      }
    }
  }
  if (sp.comment && sp.comment->text.find(')') != std::string::npos) {
    cx.report(diag::compat_comment_paren(cx.at(sp.comment->range)));
  }
  for (const ir::Parameter& p : sp.parameters) {
    if (p.type == ir::ParamType::point) cx.report(diag::compat_point_parameter(cx.at(p.range), p.name));
  }
  // Step ids are `unsigned short` in the library.
  auto wraps = [&](const ir::Integer& id) {
    if (id.value > 65535) cx.report(diag::compat_step_id_wraps(cx.at(id.range), id.value, id.value % 65536));
  };
  for (const ir::Step& step : sp.steps) {
    wraps(step.id);
    for (const ir::Transition& t : step.transitions) {
      if (const auto* next = std::get_if<ir::NextStep>(&t.value)) wraps(next->step);
    }
  }
  // Times are `unsigned int` in the library: past 2^32 - 1 its parse fails
  // (found by the mutation campaign, tests/compat/regressions/).
  for (const ir::Step& step : sp.steps) {
    for (const auto* t : {&step.wait_time, &step.abort_time}) {
      if (*t && (*t)->value > 4294967295.0) {
        cx.report(diag::compat_unsigned_range(cx.at((*t)->range), t == &step.wait_time ? ":waitTime" : ":abortTime"));
      }
    }
  }
  ConstructChecker(cx).walk(sp);
}

}  // namespace setplay::sema

namespace setplay {

void check_compat_no_setplay(FileId file, std::string_view text, std::vector<Diagnostic>& found) {
  const std::size_t at = text.find(';');
  if (at == std::string_view::npos) return;
  const std::size_t end = std::min(text.find('\n', at), text.size());
  found.push_back(diag::compat_line_comment(
                      Location{file, {static_cast<std::uint32_t>(at), static_cast<std::uint32_t>(end)}, Precision::column})
                      .note(Location{}, "the file has no setplay: the original library reads its comments as a setplay "
                                        "header and fails"));
}

}  // namespace setplay
