// `<setplay>` and its parameter declarations (docs/language.md §3).
#include "../common/value_limits.hpp"
#include "reader.hpp"

namespace setplay::xml {

namespace {

std::optional<ir::ParamType> param_type(std::string_view head) {
  if (head == "integer") return ir::ParamType::integer;
  if (head == "decimal") return ir::ParamType::decimal;
  if (head == "ptVar") return ir::ParamType::point;
  if (head == "regVar") return ir::ParamType::region;
  return std::nullopt;
}

// Free text goes back between `(` and `)`: its parentheses must balance.
std::optional<std::string> unbalanced(std::string_view text) {
  std::size_t depth = 0;
  for (char c : text) {
    if (c == '(') ++depth;
    if (c == ')') {
      if (depth == 0) return std::string("a `)` closes nothing");
      --depth;
    }
  }
  if (depth > 0) return fmt::format("{} `(` never closed", depth);
  return std::nullopt;
}
}  // namespace

std::optional<ir::Parameter> Reader::parameter(const XMLElement* e) {
  ir::Parameter param;
  param.comments = take_comments();
  CommentSink sink(*this, param.comments);
  auto type = param_type(e->Name());
  if (!type) {
    reject(e, Kind::parameter);
    return std::nullopt;
  }
  param.type = *type;
  param.range = range(e);
  XmlArgs args(*this, e, keys_of(FormId::param_integer));
  std::optional<std::string> name;
  while (args.next()) {
    param.name_range = loc_value(e, args.attribute()).range;
    name = name_value(e, args.attribute(), "a parameter name");
  }
  if (!args.finish() || !name) return std::nullopt;
  param.name = *name;
  return param;
}

std::optional<ir::Setplay> Reader::setplay(const XMLElement* e) {
  ir::Setplay sp;
  sp.comments = take_comments();
  CommentSink sink(*this, sp.comments);
  std::size_t errors_before = error_count();
  sp.range = range(e);
  XmlArgs args(*this, e, keys_of(FormId::setplay));
  while (auto key = args.next()) {
    const XMLAttribute* a = args.attribute();
    const XMLElement* holder = args.element();
    switch (*key) {
      case 0:
        sp.name_range = loc_value(e, a).range;
        if (auto n = name_value(e, a, "`name`")) sp.name = *n;
        break;
      case 1:
        sp.id = integer(e, a, "the setplay `id`", 0, limits::kMaxId);
        break;
      case 2: {
        std::string_view text = trim_xml_space(a->Value());
        sp.invertible_range = loc_value(e, a).range;
        if (text == "true" || text == "false") {
          sp.invertible = text == "true";
        } else {
          report(diag::bad_boolean(loc_value(e, a), text));
        }
        break;
      }
      case 3: {
        std::string_view text = trim_xml_space(a->Value());
        if (lexical::is_version_token(text)) {
          sp.version = std::string(text);
        } else {
          report(diag::wrong_value_kind(loc_value(e, a), "a version token (no blanks or parentheses)",
                                        fmt::format("`{}`", text)));
        }
        break;
      }
      case 4:
        free_text(holder, sp);
        break;
      case 5:
        list(holder, false, [&](const XMLElement* item) {
          auto p = parameter(item);
          if (p) sp.parameters.push_back(std::move(*p));
          return p.has_value();
        });
        break;
      case 6:
        if (auto players = player_list(holder, true)) sp.players = std::move(*players);
        break;
      case 7:
        sp.abort_condition = condition_in(holder);
        break;
      default:
        list(holder, false, [&](const XMLElement* item) {
          auto s = step(item);
          if (s) sp.steps.push_back(std::move(*s));
          return s.has_value();
        });
    }
  }
  args.finish();
  sp.has_errors = error_count() != errors_before;
  return sp;
}

// `<comment>free text</comment>`: all its text, verbatim.
void Reader::free_text(const XMLElement* holder, ir::Setplay& sp) {
  no_attributes(holder);
  std::string text;
  for (const XMLNode* n = holder->FirstChild(); n != nullptr; n = n->NextSibling()) {
    if (const auto* t = n->ToText()) {
      text += t->Value() != nullptr ? t->Value() : "";
    } else if (const auto* c = n->ToComment()) {
      collect(c);
    } else if (const auto* child = n->ToElement()) {
      flush_comments();
      report(diag::unexpected_argument(loc(child), what(child), "<comment>"));
      return;
    }
  }
  flush_comments();
  if (auto why = unbalanced(text)) {
    report(diag::xml_unbalanced_free_text(loc(holder), *why));
    return;
  }
  sp.comment = ir::FreeText{std::move(text), range(holder)};
}

}  // namespace setplay::xml
