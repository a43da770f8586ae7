// Roles and parameters: declared once, declared before use, used as the right
// type, used at all. Also the setplay's own `:id`.
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "context.hpp"
#include "setplay/diagnostics/suggest.hpp"
#include "setplay/geometry/regions.hpp"
#include "walk.hpp"

namespace setplay::sema {

namespace {

struct Declared {
  SourceRange range;
  bool used = false;
};

struct RoleDecl : Declared {};
struct ParamDecl : Declared {
  ir::ParamType type = ir::ParamType::decimal;
};

std::string_view article_name(ir::ParamType t) {
  switch (t) {
    case ir::ParamType::integer: return "an integer";
    case ir::ParamType::decimal: return "a decimal";
    case ir::ParamType::point: return "a point";
    case ir::ParamType::region: return "a region";
  }
  return "a value";
}

// Integers may stand for decimals; points for regions (a point is a region).
bool fits(ir::ParamType type, ir::ParamType slot) {
  switch (slot) {
    case ir::ParamType::integer: return type == ir::ParamType::integer;
    case ir::ParamType::decimal: return type == ir::ParamType::decimal || type == ir::ParamType::integer;
    case ir::ParamType::point: return type == ir::ParamType::point;
    case ir::ParamType::region: return type == ir::ParamType::region || type == ir::ParamType::point;
  }
  return false;
}

// Beyond nearest()'s candidate bound it would suggest nothing: the declared
// names (the user's, any number of them) are not even copied.
template <typename Map>
std::optional<std::string_view> nearest_key(std::string_view word, const Map& map) {
  if (map.size() > kMaxSuggestionCandidates) return std::nullopt;
  std::vector<std::string_view> names;
  for (const auto& [name, _] : map) names.push_back(name);
  return nearest(word, names);
}

class Resolver : public Walker {
 public:
  Resolver(const Context& cx, std::map<std::string, RoleDecl>& roles, std::map<std::string, ParamDecl>& params)
      : cx_(cx), roles_(roles), params_(params) {}

 private:
  void on_player(const ir::PlayerRef& p, PlayerUse use) override {
    const auto* role = std::get_if<ir::RoleRef>(&p.value);
    if (role == nullptr || use == PlayerUse::declaration) return;
    auto it = roles_.find(role->name);
    if (it != roles_.end()) {
      it->second.used = true;
      return;
    }
    auto d = diag::undeclared_role(cx_.at(role->range), role->name);
    if (auto near = nearest_key(role->name, roles_); near && role->bare) {
      d.message += fmt::format("; did you mean `{}`?", *near);
      d.fix(cx_.at(role->range), std::string(*near));
    }
    cx_.report(std::move(d));
  }

  void on_param(const ir::ParamRef& ref, ir::ParamType slot) override {
    auto it = params_.find(ref.name);
    if (it == params_.end()) {
      auto d = diag::undeclared_parameter(cx_.at(ref.range), ref.name);
      if (slot == ir::ParamType::region && !ref.written_type && geometry::is_named_region(ref.name)) {
        // A bare name is a parameter; a named region needs `regNamed`.
        d.message += fmt::format("; for the named region write `(regNamed :name {})`", ref.name);
        d.fix(cx_.at(ref.range), fmt::format("(regNamed :name {})", ref.name));
      } else if (auto near = nearest_key(ref.name, params_)) {
        d.message += fmt::format("; did you mean `{}`?", *near);
        if (!ref.written_type) d.fix(cx_.at(ref.range), std::string(*near));
      }
      cx_.report(std::move(d));
      return;
    }
    it->second.used = true;
    if (ref.written_type && *ref.written_type != it->second.type) {
      cx_.report(diag::parameter_type_mismatch(cx_.at(ref.range), ref.name, article_name(it->second.type),
                                               article_name(*ref.written_type))
                     .note(cx_.at(it->second.range), "declared here"));
    } else if (!fits(it->second.type, slot)) {
      cx_.report(diag::parameter_type_mismatch(cx_.at(ref.range), ref.name, article_name(it->second.type),
                                               article_name(slot))
                     .note(cx_.at(it->second.range), "declared here"));
    }
  }

  const Context& cx_;
  std::map<std::string, RoleDecl>& roles_;
  std::map<std::string, ParamDecl>& params_;
};

// The declarations first, then every use (the walk), then what was never used.
class Declarations : public Pass {
 public:
  Declarations(const Context& cx, const ir::Setplay& sp) : cx_(cx), sp_(sp), resolver_(cx, roles_, params_) {
    for (const ir::PlayerRef& p : sp.players.items) {
      const auto* role = std::get_if<ir::RoleRef>(&p.value);
      if (role == nullptr) continue;
      if (role->bare) cx.report(diag::bare_role_in_players(cx.at(role->range), role->name)
                                    .fix(cx.at(role->range), fmt::format("(playerRole :roleName {})", role->name)));
      auto [it, fresh] = roles_.emplace(role->name, RoleDecl{{role->range}});
      if (!fresh) {
        cx.report(diag::duplicate_role(cx.at(role->range), role->name).note(cx.at(it->second.range), "first declared here"));
      }
    }
    for (const ir::Parameter& p : sp.parameters) {
      auto [it, fresh] = params_.emplace(p.name, ParamDecl{{p.name_range}, p.type});
      if (!fresh) {
        cx.report(diag::duplicate_parameter(cx.at(p.name_range), p.name).note(cx.at(it->second.range), "first declared here"));
      }
    }
    resolver_.walk_setplay(sp);
  }

  void step(std::size_t, const ir::Step& step) override { resolver_.walk_step(step); }

  void finish() override {
    for (const auto& [name, decl] : roles_) {
      if (!decl.used) cx_.report(diag::unused_role(cx_.at(decl.range), name));
    }
    for (const auto& [name, decl] : params_) {
      if (!decl.used) cx_.report(diag::unused_parameter(cx_.at(decl.range), name));
    }
    if (sp_.invertible.value_or(false) && (!sp_.id || sp_.id->value == 0)) {
      cx_.report(diag::invertible_without_id(cx_.at(sp_.id ? sp_.id->range : sp_.invertible_range)));
    } else if (!sp_.id && cx_.options.league) {
      // Only where messages are checked: the paper's own figures have no id.
      cx_.report(diag::missing_setplay_id(cx_.at(sp_.name_range), sp_.name));
    }
  }

 private:
  const Context& cx_;
  const ir::Setplay& sp_;
  std::map<std::string, RoleDecl> roles_;
  std::map<std::string, ParamDecl> params_;
  Resolver resolver_;
};

}  // namespace

std::unique_ptr<Pass> declarations_pass(const Context& cx, const ir::Setplay& sp) {
  return std::make_unique<Declarations>(cx, sp);
}

}  // namespace setplay::sema
