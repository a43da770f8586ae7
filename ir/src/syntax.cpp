#include "setplay/syntax/forms.hpp"

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <variant>

#include "setplay/ir/ir.hpp"

namespace setplay::syntax {

namespace {

// --- the table against the IR: for the kinds that are one IR variant, row i
// of the kind is alternative i (unboxed).
template <typename T>
struct Unbox {
  using type = T;
};
template <typename T>
struct Unbox<ir::Box<T>> {
  using type = T;
};

template <Kind K>
struct VariantOf {
  using type = std::variant<>;
};
template <>
struct VariantOf<Kind::action> {
  using type = decltype(ir::Action::value);
};
template <>
struct VariantOf<Kind::condition> {
  using type = decltype(ir::Condition::value);
};
template <>
struct VariantOf<Kind::transition> {
  using type = decltype(ir::Transition::value);
};

template <Kind K, typename T>
constexpr bool is_alternative(std::size_t index) {
  using V = typename VariantOf<K>::type;
  if constexpr (std::variant_size_v<V> == 0) {
    return true;  // not a variant kind: nothing to tie
  } else {
    return [&]<std::size_t... I>(std::index_sequence<I...>) {
      return ((I == index && std::is_same_v<typename Unbox<std::variant_alternative_t<I, V>>::type, T>) || ...);
    }(std::make_index_sequence<std::variant_size_v<V>>{});
  }
}

template <Kind K>
constexpr std::size_t rows_of() {
  std::size_t n = 0;
  for (const Form& f : kForms) n += f.kind == K ? 1 : 0;
  return n;
}

#define SETPLAY_FORM(id, kind, head, xml, type, ...)                                        \
  static_assert(is_alternative<Kind::kind, type>(place_in_kind(FormId::id)),             \
                "forms.def: row `" #id "` is not the IR variant's alternative at its place");
#include "setplay/syntax/forms.def"
#undef SETPLAY_FORM

static_assert(rows_of<Kind::action>() == std::variant_size_v<VariantOf<Kind::action>::type>);
static_assert(rows_of<Kind::condition>() == std::variant_size_v<VariantOf<Kind::condition>::type>);
static_assert(rows_of<Kind::transition>() == std::variant_size_v<VariantOf<Kind::transition>::type>);

// Row ids are the table's indices.
constexpr bool ids_in_order() {
  for (std::size_t i = 0; i < kFormCount; ++i) {
    if (static_cast<std::size_t>(kForms[i].id) != i) return false;
  }
  return true;
}
static_assert(ids_in_order());

// XML-only keys come last, so that the s-expression keys are a prefix.
constexpr bool xml_keys_last() {
  for (const Form& f : kForms) {
    bool xml_seen = false;
    for (const Key& k : f.keys) {
      if (xml_seen && !k.xml_only) return false;
      xml_seen = xml_seen || k.xml_only;
    }
  }
  return true;
}
static_assert(xml_keys_last());

// --- the canonical writer's key order (forms.def's SETPLAY_WRITE_ORDER)
struct WriteOrder {
  FormId id;
  std::span<const std::string_view> keys;
};
#define SETPLAY_WRITE_ORDER(id, ...) constexpr std::string_view id##_write_order[] = {__VA_ARGS__};
#include "setplay/syntax/forms.def"
#undef SETPLAY_WRITE_ORDER
constexpr WriteOrder kWriteOrders[] = {
#define SETPLAY_WRITE_ORDER(id, ...) {FormId::id, id##_write_order},
#include "setplay/syntax/forms.def"
#undef SETPLAY_WRITE_ORDER
    {FormId::setplay, {}},  // the end (a row may have no order of its own)
};
constexpr std::span<const WriteOrder> write_orders() { return std::span(kWriteOrders).first(std::size(kWriteOrders) - 1); }

// Each order lists every key of its row once, and nothing else.
constexpr bool orders_are_permutations() {
  for (const WriteOrder& o : write_orders()) {
    const auto all = form(o.id).keys;
    if (o.keys.size() != all.size()) return false;
    for (const Key& k : all) {
      std::size_t seen = 0;
      for (std::string_view name : o.keys) seen += name == k.name ? 1 : 0;
      if (seen != 1) return false;
    }
  }
  return true;
}
static_assert(orders_are_permutations(), "forms.def: a SETPLAY_WRITE_ORDER does not list each key of its row once");

template <Syntax S>
std::span<const std::string_view> heads_in(Kind kind) {
  using detail::kHeads;
  switch (kind) {
    case Kind::none: return {};
    case Kind::setplay: return kHeads<Kind::setplay, S>;
    case Kind::step: return kHeads<Kind::step, S>;
    case Kind::participation: return kHeads<Kind::participation, S>;
    case Kind::transition: return kHeads<Kind::transition, S>;
    case Kind::directive: return kHeads<Kind::directive, S>;
    case Kind::action: return kHeads<Kind::action, S>;
    case Kind::condition: return kHeads<Kind::condition, S>;
    case Kind::player: return kHeads<Kind::player, S>;
    case Kind::parameter: return kHeads<Kind::parameter, S>;
    case Kind::point: return kHeads<Kind::point, S>;
    case Kind::region: return kHeads<Kind::region, S>;
    case Kind::object: return kHeads<Kind::object, S>;
  }
  return {};
}

}  // namespace

std::span<const std::string_view> heads(Kind kind, Syntax s) {
  return s == Syntax::sexpr ? heads_in<Syntax::sexpr>(kind) : heads_in<Syntax::xml>(kind);
}

bool head_fits(Kind kind, Syntax s, std::string_view head) {
  auto h = heads(kind, s);
  return std::find(h.begin(), h.end(), head) != h.end();
}

std::string_view noun(Kind kind) {
  switch (kind) {
    case Kind::none: return "form";
    case Kind::setplay: return "setplay";
    case Kind::step: return "step";
    case Kind::participation: return "participant";
    case Kind::transition: return "transition";
    case Kind::directive: return "directive";
    case Kind::action: return "action";
    case Kind::condition: return "condition";
    case Kind::player: return "player";
    case Kind::parameter: return "parameter";
    case Kind::point: return "point";
    case Kind::region: return "region";
    case Kind::object: return "attention object";
  }
  return "form";
}

Kind kind_of_head(std::string_view head, Syntax s) {
  // The order decides for heads in two catalogues: `ptVar` is a parameter,
  // `playerRole` a participant.
  for (Kind kind : {Kind::setplay, Kind::step, Kind::transition, Kind::directive, Kind::action, Kind::condition,
                    Kind::parameter, Kind::region, Kind::participation}) {
    if (head_fits(kind, s, head)) return kind;
  }
  return Kind::none;
}

std::size_t write_rank(FormId id, std::string_view name) {
  for (const WriteOrder& o : write_orders()) {
    if (o.id != id) continue;
    for (std::size_t i = 0; i < o.keys.size(); ++i) {
      if (o.keys[i] == name) return i;
    }
    return o.keys.size();
  }
  return key_index(id, name).value_or(form(id).keys.size());
}

std::optional<FormId> find(Kind kind, Syntax s, std::string_view head) {
  for (const Form& f : kForms) {
    if (f.kind == kind && f.spelling(s) == head) return f.id;
  }
  return std::nullopt;
}

}  // namespace setplay::syntax
