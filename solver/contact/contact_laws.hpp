#pragma once
// The registry of contact laws (disc-disc and disc-wall contacts; the clusters' bonds are the
// paper's linear springs, contact/bonds.hpp). A law is one file under contact/ defining a struct
// with the interface of the reference law, contact/linear_spring_law.hpp:
//   name                      the value of the scene key contact_law
//   read(table, fallback)     its parameters from a [material] or [[wall]] table
//   Pass, pass(), force(...)  the hot form: a force pass takes pass() once and calls force per contact
//   force_now, sliding        the force at an instant and its Coulomb state (contacts file)
//   elastic_energy, normal_energy, normal_spring_force, tangential_spring_force,
//   normal_stiffness, critical_step
// and one alternative in ContactLaw below. The force passes are templates on the law, chosen once per
// pass by std::visit, so the law's force is inlined in the pair loop.
#include <string>
#include <variant>
#include <vector>

#include "contact/linear_spring_law.hpp"
#include "io/toml_reader.hpp"

namespace dem2d {

using ContactLaw = std::variant<LinearSpringLaw>;

// The names of the registered laws, in the order of ContactLaw.
std::vector<std::string> contact_law_names();
std::string contact_law_name(const ContactLaw& law);

// The law a table names with its key contact_law (default: the fallback's law, else "linear") and
// its parameters; a fallback of the same law supplies the keys not given.
ContactLaw read_contact_law(TomlTable& t, const ContactLaw* fallback);

// The linear law's parameters of a law that is the linear one (throws std::bad_variant_access
// otherwise): for scenes built in code (tests, validation cases, the benchmark).
inline LinearSpringLaw& linear_law(ContactLaw& law) { return std::get<LinearSpringLaw>(law); }
inline const LinearSpringLaw& linear_law(const ContactLaw& law) { return std::get<LinearSpringLaw>(law); }

}  // namespace dem2d
