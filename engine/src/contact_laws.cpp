#include "graincal/engine/contact_laws/contact.hpp"
#include "graincal/engine/contact_laws/registry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace graincal {

double dampingRatioFromRestitution(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

namespace {
/// Pairs take the weaker of the two materials' friction and restitution (Yade's convention for
/// friction; for restitution there is no physical rule, and the weaker keeps a wall honest).
double pairFriction(const Material& a, const Material& b) {
    return std::tan(std::min(a.frictionAngle, b.frictionAngle));
}
}  // namespace

HertzMindlin::Parameters HertzMindlin::combine(const Material& a, const Material& b,
                                               const LawOptions& options) {
    const double inverseYoung = (1.0 - a.poissonRatio * a.poissonRatio) / a.youngModulus +
                                (1.0 - b.poissonRatio * b.poissonRatio) / b.youngModulus;
    const double inverseShear =
        2.0 * (2.0 - a.poissonRatio) * (1.0 + a.poissonRatio) / a.youngModulus +
        2.0 * (2.0 - b.poissonRatio) * (1.0 + b.poissonRatio) / b.youngModulus;
    const double effectiveYoung = 1.0 / inverseYoung;
    const double effectiveShear = 1.0 / inverseShear;
    const double factor = -2.0 * std::sqrt(5.0 / 6.0);
    const double betaN =
        dampingRatioFromRestitution(std::min(a.restitutionNormal, b.restitutionNormal));
    const double betaT =
        dampingRatioFromRestitution(std::min(a.restitutionTangential, b.restitutionTangential));
    return {effectiveYoung,
            effectiveShear,
            pairFriction(a, b),
            factor * betaN,
            factor * betaT * std::sqrt(4.0 * effectiveShear / effectiveYoung),
            options.clipAttractiveNormalForce};
}

LinearSpringDashpot::Parameters LinearSpringDashpot::combine(const Material& a, const Material& b,
                                                             const LawOptions& options) {
    return {a.youngModulus,
            b.youngModulus,
            a.poissonRatio,
            b.poissonRatio,
            pairFriction(a, b),
            -2.0 * dampingRatioFromRestitution(std::min(a.restitutionNormal, b.restitutionNormal)),
            -2.0 * dampingRatioFromRestitution(
                       std::min(a.restitutionTangential, b.restitutionTangential)),
            options.clipAttractiveNormalForce};
}

namespace {
template <std::size_t I = 0>
ContactLaw lawByIndex(std::string_view name) {
    if constexpr (I == std::variant_size_v<ContactLaw>) {
        std::string known;
        for (const auto& n : contactLawNames())
            known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument("contact_law = \"" + std::string(name) +
                                    "\" is not a known law; allowed: " + known);
    } else {
        using Law = std::variant_alternative_t<I, ContactLaw>;
        if (name == Law::name) return Law{};
        return lawByIndex<I + 1>(name);
    }
}

template <std::size_t... I>
std::vector<std::string> namesOf(std::index_sequence<I...>) {
    return {std::variant_alternative_t<I, ContactLaw>::name...};
}
}  // namespace

ContactLaw contactLawNamed(std::string_view name) {
    return lawByIndex(name);
}

std::string contactLawName(const ContactLaw& law) {
    return std::visit([](const auto& l) { return std::string(std::decay_t<decltype(l)>::name); },
                      law);
}

std::vector<std::string> contactLawNames() {
    return namesOf(std::make_index_sequence<std::variant_size_v<ContactLaw>>{});
}

}  // namespace graincal
