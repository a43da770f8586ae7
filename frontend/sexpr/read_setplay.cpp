// (setplay ...) and its parameter declarations (docs/language.md §3).
#include "../common/value_limits.hpp"
#include "parser.hpp"

namespace setplay::sexpr {

namespace {

std::optional<ir::ParamType> param_type(std::string_view head) {
  if (head == "integer") return ir::ParamType::integer;
  if (head == "decimal") return ir::ParamType::decimal;
  if (head == "ptVar") return ir::ParamType::point;
  if (head == "regVar") return ir::ParamType::region;
  return std::nullopt;
}
}  // namespace

std::optional<ir::Parameter> Parser::parameter() {
  ir::Parameter param;
  param.comments = take_comments();
  CommentSink sink(*this, param.comments);
  auto head = expect_form(Items::parameter);
  if (!head) return std::nullopt;
  param.type = *param_type(*head);
  auto form = open(Items::none, keys_of(FormId::param_integer));
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys_of(FormId::param_integer));
  bool ok = true;
  while (args.next()) {
    param.name_range = tok().range;
    if (auto n = name_value("a parameter name")) {
      param.name = *n;
    } else {
      ok = false;
    }
  }
  param.range = form->range(args.finish());
  if (!ok || !args.seen(0)) return std::nullopt;
  return param;
}

std::optional<ir::Setplay> Parser::setplay() {
  ir::Setplay sp;
  SpellingScope spelling(*this, sp.spelling);  // first: the comments before `(setplay` count too
  sp.comments = take_comments();
  CommentSink sink(*this, sp.comments);
  std::size_t errors_before = error_count();
  auto form = open(Items::none, keys_of(FormId::setplay));
  if (!form) return std::nullopt;
  KeywordArgs args(*this, *form, keys_of(FormId::setplay));
  while (auto key = args.next()) {
    switch (*key) {
      case 0:
        sp.name_range = tok().range;
        if (auto n = name_value("`:name`")) sp.name = *n;
        break;
      case 1:
        sp.id = integer("the setplay `:id`", 0, limits::kMaxId);
        break;
      case 2:
        sp.invertible_range = tok().range;
        if (kind() == TokenKind::name && (tok().text == "true" || tok().text == "false")) {
          sp.invertible = tok().text == "true";
          advance();
        } else {
          if (kind() == TokenKind::name || kind() == TokenKind::number) {
            report(diag::bad_boolean(loc(tok().range), tok().text));
            advance();
          } else {
            reject("`true` or `false`");
          }
        }
        break;
      case 3:
        if (kind() == TokenKind::name || kind() == TokenKind::number) {
          sp.version = std::string(tok().text);
          advance();
        } else {
          reject("a version token");
        }
        break;
      case 4:
        if (kind() == TokenKind::free_text) {
          sp.comment = ir::FreeText{std::string(tok().text), tok().range};
          advance();
        } else {
          reject("a parenthesised free text");
        }
        break;
      case 5: {
        SourceRange range;
        bool bare = false;
        list_of(Items::parameter, ":parameters", false, bare, range, [&] {
          auto p = parameter();
          if (p) sp.parameters.push_back(std::move(*p));
          return p.has_value();
        });
        break;
      }
      case 6:
        if (auto players = player_list(":players", true)) sp.players = std::move(*players);
        break;
      case 7:
        sp.abort_condition = condition();
        break;
      case 8: {
        if (kind() != TokenKind::lparen || peek_head() != "seq") {
          reject("a `(seq STEP...)` of steps");
          break;
        }
        auto seq = open(Items::step);
        if (!seq) break;
        std::size_t count = 0;
        SourceRange range;
        do {
          while (more(*seq)) {
            if (auto s = step()) sp.steps.push_back(std::move(*s));
            ++count;
          }
          range = seq->range(close(*seq));
        } while (reopen_after_extra_paren(*seq, Items::step, {range.end - 1, range.end}));
        if (count == 0) report(diag::empty_list(loc(range), ":steps"));
        break;
      }
      default:
        break;
    }
  }
  sp.range = form->range(args.finish());
  sp.has_errors = error_count() != errors_before;
  return sp;
}

}  // namespace setplay::sexpr
