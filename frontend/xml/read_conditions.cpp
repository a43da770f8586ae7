// Conditions (docs/language.md §8) and play modes (§9).
#include "../common/assemble.hpp"
#include "../common/value_limits.hpp"
#include "reader.hpp"

namespace setplay::xml {

namespace {

// A fix-it replaces attribute text, where `<` must be a character reference
// (and `>` is written as one, as the XML writer does).
std::string as_attribute_text(std::string_view op) {
  std::string out;
  for (char c : op) {
    if (c == '<') {
      out += "&lt;";
    } else if (c == '>') {
      out += "&gt;";
    } else {
      out += c;
    }
  }
  return out;
}
}  // namespace

std::optional<ir::Condition> Reader::condition_in(const XMLElement* holder) {
  std::optional<ir::Condition> out;
  one(holder, [&](const XMLElement* v) {
    out = condition(v);
    return out.has_value();
  });
  return out;
}

std::optional<ir::Condition> Reader::condition(const XMLElement* e) {
  ir::Condition cond;
  cond.comments = take_comments();
  CommentSink sink(*this, cond.comments);
  const std::string_view h = e->Name();
  if (!fits(Kind::condition, h)) {
    reject(e, Kind::condition);
    return std::nullopt;
  }
  cond.range = range(e);

  if (assemble::is_constant_condition(h)) {
    if (!no_arguments(e)) return std::nullopt;
    cond.value = assemble::constant_condition(h);
    return cond;
  }
  if (assemble::is_logical_condition(h)) {
    no_attributes(e);
    std::vector<ir::Condition> operands;
    bool ok = true;
    std::size_t count = 0;
    Children children(*this, e);
    for (const XMLElement* c = children.next(); c != nullptr; c = children.next()) {
      auto operand = condition(c);
      ok = ok && operand.has_value();
      if (operand) operands.push_back(std::move(*operand));
      ++count;
    }
    if (h == "not" ? count != 1 : count == 0) {
      report(diag::wrong_arity(loc(e), fmt::format("<{}>", h), h == "not" ? "exactly 1 condition" : "at least 1 condition",
                               count));
      return std::nullopt;
    }
    if (!ok) return std::nullopt;
    cond.value = assemble::logical_condition(h, std::move(operands));
    return cond;
  }
  if (h == "playm") {
    XmlArgs args(*this, e, keys_of(FormId::playm));
    std::optional<ir::PlayMode> mode;
    SourceRange mode_range;
    while (args.next()) {
      std::string_view text = trim_xml_space(args.attribute()->Value());
      Location at = loc_value(e, args.attribute());
      mode_range = at.range;
      mode = ir::parse_play_mode(text);
      if (!mode) {
        auto d = diag::unknown_play_mode(at, text);
        if (auto near = ir::suggest_play_mode(text)) {
          d.message += fmt::format("; did you mean `{}`?", *near);
          d.fix(at, std::string(*near));
        }
        report(std::move(d));
      }
    }
    if (!args.finish() || !mode) return std::nullopt;
    cond.value = ir::CondPlayMode{*mode, mode_range};
    return cond;
  }
  if (assemble::is_comparison_condition(h)) {
    XmlArgs args(*this, e, keys_of(FormId::time));
    ir::Comparison cmp;
    bool ok = true;
    while (auto key = args.next()) {
      const XMLAttribute* a = args.attribute();
      if (*key == 0) {
        std::string_view text = trim_xml_space(a->Value());
        cmp.op_range = loc_value(e, a).range;
        if (auto op = ir::parse_compare_op(text)) {
          cmp.op = *op;
        } else {
          auto d = diag::unknown_comparison(loc_value(e, a), text);
          if (auto near = ir::suggest_compare_op(text)) {
            d.message += fmt::format("; did you mean `{}`?", *near);
            d.fix(loc_value(e, a), as_attribute_text(*near));
          }
          report(std::move(d));
          ok = false;
        }
      } else {
        auto value = integer(e, a, fmt::format("the `<{}>` value", h), limits::comparison_minimum(h),
                             limits::kMaxCount);
        if (value) {
          cmp.value = *value;
        } else {
          ok = false;
        }
      }
    }
    if (!args.finish() || !ok) return std::nullopt;
    cond.value = assemble::comparison_condition(h, cmp);
    return cond;
  }
  if (h == "bpos") {
    XmlArgs args(*this, e, keys_of(FormId::bpos));
    std::optional<ir::Region> r;
    while (args.next()) r = region_in(args.element());
    if (!args.finish() || !r) return std::nullopt;
    cond.value = ir::CondBallPos{std::move(*r)};
    return cond;
  }
  if (h == "ppos") {
    XmlArgs args(*this, e, keys_of(FormId::ppos));
    ir::CondPlayerPos ppos;
    bool ok = true;
    while (auto key = args.next()) {
      switch (*key) {
        case 0: {
          auto players = player_list(args.element());
          ok = ok && players.has_value();
          if (players) ppos.players = std::move(*players);
          break;
        }
        case 1:
          ppos.min = integer_value(e, args.attribute(), args.element(), "`min`");
          ok = ok && ppos.min.has_value();
          break;
        case 2:
          ppos.max = integer_value(e, args.attribute(), args.element(), "`max`");
          ok = ok && ppos.max.has_value();
          break;
        default: {
          auto r = region_in(args.element());
          ok = ok && r.has_value();
          if (r) ppos.region = std::move(*r);
        }
      }
    }
    if (!args.finish() || !ok) return std::nullopt;
    cond.value = std::move(ppos);
    return cond;
  }
  if (assemble::is_players_condition(h)) {
    XmlArgs args(*this, e, keys_of(FormId::bowner));
    std::optional<ir::PlayerList> players;
    while (args.next()) players = player_list(args.element());
    if (!args.finish() || !players) return std::nullopt;
    cond.value = assemble::players_condition(h, std::move(*players));
    return cond;
  }
  // canPassPl / canPassReg
  const bool to_region = h == "canPassReg";
  XmlArgs args(*this, e, keys_of(FormId::can_pass_pl));
  std::optional<ir::PlayerList> from, to_players;
  std::optional<ir::Region> to_region_value;
  while (auto key = args.next()) {
    if (*key == 0) {
      from = player_list(args.element());
    } else if (to_region) {
      to_region_value = region_in(args.element());
    } else {
      to_players = player_list(args.element());
    }
  }
  if (!args.finish() || !from || (to_region ? !to_region_value : !to_players)) return std::nullopt;
  if (to_region) {
    cond.value = ir::CondCanPassRegion{std::move(*from), std::move(*to_region_value)};
  } else {
    cond.value = ir::CondCanPassPlayer{std::move(*from), std::move(*to_players)};
  }
  return cond;
}

}  // namespace setplay::xml
