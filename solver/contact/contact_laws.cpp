#include "contact/contact_laws.hpp"

#include <set>
#include <utility>

namespace dem2d {

namespace {

template <std::size_t... I>
std::vector<std::string> names_of(std::index_sequence<I...>) {
  return {std::string(std::variant_alternative_t<I, ContactLaw>::name)...};
}

// The alternative I if it is named `name`: read from t, with the fallback's values when it is the same law.
template <std::size_t I>
bool read_if_named(const std::string& name, TomlTable& t, const ContactLaw* fallback, ContactLaw& out) {
  using Law = std::variant_alternative_t<I, ContactLaw>;
  if (name != Law::name) return false;
  out.template emplace<I>(Law::read(t, fallback ? std::get_if<I>(fallback) : nullptr));
  return true;
}

template <std::size_t... I>
ContactLaw read_named(const std::string& name, TomlTable& t, const ContactLaw* fallback, std::index_sequence<I...>) {
  ContactLaw law;
  (read_if_named<I>(name, t, fallback, law) || ...);
  return law;
}

constexpr auto kLaws = std::make_index_sequence<std::variant_size_v<ContactLaw>>{};

}  // namespace

std::vector<std::string> contact_law_names() { return names_of(kLaws); }

std::string contact_law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(l.name); }, law);
}

ContactLaw read_contact_law(TomlTable& t, const ContactLaw* fallback) {
  const std::vector<std::string> names = contact_law_names();
  const std::string name = t.text("contact_law", fallback ? contact_law_name(*fallback) : names.front(),
                                  std::set<std::string>(names.begin(), names.end()));
  return read_named(name, t, fallback, kLaws);
}

}  // namespace dem2d
