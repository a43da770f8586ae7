// Keyword arguments of an XML form: attributes and keyword elements, in
// document order, with the s-expression reader's diagnostics.
#include <string>
#include <vector>

#include "reader.hpp"
#include "setplay/diagnostics/suggest.hpp"

namespace setplay::xml {

XmlArgs::XmlArgs(Reader& reader, const XMLElement* form, std::span<const XKey> keys)
    : reader_(reader), form_(form), keys_(keys), seen_(keys.size()), where_(keys.size()),
      next_attribute_(form->FirstAttribute()), elements_(reader, form) {}

Location XmlArgs::key_location(std::size_t index) const { return where_[index]; }

bool XmlArgs::mark_seen(std::size_t index, Location at, bool as_element) {
  if (seen_[index]) {
    std::string key = as_element ? fmt::format("<{}>", keys_[index].name) : std::string(keys_[index].name);
    reader_.report(diag::repeated_keyword(at, key, fmt::format("<{}>", form_->Name()))
                       .note(where_[index], "first given here"));
    return false;
  }
  seen_[index] = true;
  where_[index] = at;
  return true;
}

namespace {
template <typename Accepts>
std::optional<std::size_t> find_key(std::span<const XKey> keys, std::string_view name, Accepts accepts) {
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (keys[i].name == name && accepts(keys[i].as)) return i;
  }
  return std::nullopt;
}

// Whether `form` gives the key `name`, as an attribute or an element.
bool gives(const XMLElement* form, std::string_view name) {
  const std::string key(name);
  return form->Attribute(key.c_str()) != nullptr || form->FirstChildElement(key.c_str()) != nullptr;
}

// The nearest key to a misspelt `name`, among those the form does not give
// already: `nme` beside `name` is not a second `name`.
template <typename Accepts>
std::optional<std::string_view> suggest(const XMLElement* form, std::span<const XKey> keys, std::string_view name,
                                        Accepts accepts) {
  std::vector<std::string_view> candidates;
  for (const XKey& k : keys) {
    if (accepts(k.as) && !gives(form, k.name)) candidates.push_back(k.name);
  }
  return nearest(name, candidates);
}

bool as_attribute(KeyAs as) { return as != KeyAs::element; }
bool as_element(KeyAs as) { return as != KeyAs::attribute; }
}  // namespace

bool XmlArgs::known_attribute(const XMLAttribute* a, std::size_t& index) {
  std::string_view name = a->Name();
  if (name == "xmlns") {
    if (std::string_view(a->Value()) != kNamespace) {
      reader_.report(diag::xml_wrong_namespace(reader_.loc_value(form_, a), form_->Name(), kNamespace,
                                               fmt::format("`{}`", a->Value())));
    }
    return false;
  }
  if (name.starts_with("xmlns:")) return false;  // other vocabularies may be declared
  if (auto i = find_key(keys_, name, as_attribute)) {
    index = *i;
    return true;
  }
  auto d = diag::unknown_keyword(reader_.loc_name(form_, a), name, fmt::format("<{}>", form_->Name()));
  auto near = suggest(form_, keys_, name, as_attribute);
  if (near) {
    d.message += fmt::format("; did you mean `{}`?", *near);
    d.fix(reader_.loc_name(form_, a), std::string(*near));
  }
  reader_.report(std::move(d));
  // Go on as if the suggestion had been written, as the s-expression reader does.
  if (near) {
    index = *find_key(keys_, *near, as_attribute);
    return !seen_[index];
  }
  return false;
}

bool XmlArgs::known_element(const XMLElement* e, std::size_t& index) {
  std::string_view name = e->Name();
  if (auto i = find_key(keys_, name, as_element)) {
    index = *i;
    return true;
  }
  auto d = diag::unknown_keyword(reader_.loc_tag_name(e), fmt::format("<{}>", name), fmt::format("<{}>", form_->Name()));
  auto near = suggest(form_, keys_, name, as_element);
  if (near) {
    d.message += fmt::format("; did you mean `<{}>`?", *near);
    reader_.fix_tag_name(d, e, *near);
  } else if (auto kind = kind_of(name)) {
    // Say which keyword element would hold it, if this form has one for it.
    std::string_view holder;
    for (const XKey& k : keys_) {
      if (k.as == KeyAs::attribute) continue;
      if (holder.empty() || (*kind == Kind::condition && (k.name == "condition" || k.name == "abortCond"))) {
        holder = k.name;
      }
    }
    if (!holder.empty()) {
      d.note(Location{}, fmt::format("a form goes inside the element of its keyword, e.g. `<{0}>...</{0}>`", holder));
    }
  }
  reader_.report(std::move(d));
  if (near) {
    index = *find_key(keys_, *near, as_element);
    return !seen_[index];
  }
  return false;
}

std::optional<std::size_t> XmlArgs::next() {
  attribute_ = nullptr;
  element_ = nullptr;
  while (next_attribute_ != nullptr) {
    const XMLAttribute* a = next_attribute_;
    next_attribute_ = a->Next();
    std::size_t index = 0;
    if (!known_attribute(a, index)) continue;
    if (!mark_seen(index, reader_.loc_name(form_, a), false)) continue;
    attribute_ = a;
    return index;
  }
  while (const XMLElement* e = elements_.next()) {
    reader_.flush_comments();  // a keyword element is no commentable node
    std::size_t index = 0;
    if (!known_element(e, index)) continue;
    if (!mark_seen(index, reader_.loc(e), true)) continue;
    element_ = e;
    return index;
  }
  return std::nullopt;
}

bool XmlArgs::finish() {
  reader_.flush_comments();
  bool ok = true;
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (!keys_[i].required || seen_[i]) continue;
    std::string key = keys_[i].as == KeyAs::element ? fmt::format("<{}>", keys_[i].name) : std::string(keys_[i].name);
    reader_.report(diag::missing_keyword(reader_.loc(form_), fmt::format("<{}>", form_->Name()), key));
    ok = false;
  }
  return ok;
}
}  // namespace setplay::xml
