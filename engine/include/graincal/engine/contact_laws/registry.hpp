#pragma once
// The contact laws the engine knows, by name. Adding a law: write its file (see contact.hpp for
// what it provides) and add it to this list; the integrator and the collider do not change.

#include "graincal/engine/contact_laws/hertz_mindlin.hpp"
#include "graincal/engine/contact_laws/linear_spring_dashpot.hpp"

#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace graincal {

using ContactLaw = std::variant<HertzMindlin, LinearSpringDashpot>;

/// The law registered under `name`; throws InvalidParameter-like std::invalid_argument listing
/// the known names otherwise.
ContactLaw contactLawNamed(std::string_view name);
std::string contactLawName(const ContactLaw& law);
std::vector<std::string> contactLawNames();

}  // namespace graincal
