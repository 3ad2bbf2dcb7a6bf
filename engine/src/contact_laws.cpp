#include "graincal/engine/contact_laws/contact.hpp"
#include "graincal/engine/contact_laws/profiles.hpp"
#include "graincal/engine/contact_laws/registry.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <numbers>
#include <stdexcept>
#include <utility>

namespace graincal {

double dampingRatioFromRestitution(double restitution) {
    if (restitution >= 1.0) return 0.0;
    const double l = std::log(restitution);
    return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

namespace {

// Rebound of the dimensionless clipped Hertzian impact x'' = −x^{3/2} − 2 β' √(3/2) x^{1/4} x',
// x(0) = 0, x'(0) = 1, the contact ending where its force first vanishes: e = −x' there.
// Fourth-order Runge–Kutta; the step is 1/2000 of the contact's dimensionless duration (~3.2).
double clippedHertzRestitution(double ratio) {
    const double damping = 2.0 * ratio * std::sqrt(1.5);
    const auto acceleration = [damping](double x, double v) {
        const double overlap = std::max(x, 0.0);
        return -std::pow(overlap, 1.5) - damping * std::pow(overlap, 0.25) * v;
    };
    constexpr double step = 1e-3;
    double x = 0.0;
    double v = 1.0;
    for (int k = 0; k < 1'000'000; ++k) {
        const double a1 = acceleration(x, v);
        const double a2 = acceleration(x + 0.5 * step * v, v + 0.5 * step * a1);
        const double a3 = acceleration(x + 0.5 * step * (v + 0.5 * step * a1), v + 0.5 * step * a2);
        const double a4 = acceleration(x + step * (v + 0.5 * step * a2), v + step * a3);
        x += step * (v + step * (a1 + a2 + a3) / 6.0);
        v += step * (a1 + 2.0 * a2 + 2.0 * a3 + a4) / 6.0;
        if (v < 0.0 && (x <= 0.0 || acceleration(x, v) >= 0.0)) return -v;
    }
    return 0.0;
}

}  // namespace

double clippedHertzDampingRatio(double restitution) {
    if (restitution >= 1.0) return 0.0;
    // Each solve costs a few ms; a simulation combines its material pairs again at every stage.
    static std::mutex mutex;
    static std::map<double, double> solved;
    const std::lock_guard lock(mutex);
    if (const auto found = solved.find(restitution); found != solved.end()) return found->second;
    double low = 0.0;
    double high = 4.0;
    for (int k = 0; k < 40; ++k) {
        const double middle = 0.5 * (low + high);
        (clippedHertzRestitution(middle) > restitution ? low : high) = middle;
    }
    return solved[restitution] = 0.5 * (low + high);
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
    const double betaT = options.tangentialDamping == TangentialDamping::TangentialRestitution
                             ? dampingRatioFromRestitution(
                                   std::min(a.restitutionTangential, b.restitutionTangential))
                             : betaN;
    // γ_t is stored relative to √(S_n m*): √(S_t/S_n) = √(4G*/E*) turns it into √(S_t m*).
    const double stiffnessRatio = options.tangentialDamping == TangentialDamping::NormalDashpot
                                      ? 1.0
                                      : std::sqrt(4.0 * effectiveShear / effectiveYoung);
    // factor·β = 2β' in Yade's terms (β' = −√(5/6) β).
    const double normalDamping =
        options.clipAttractiveNormalForce && options.restitutionAfterClipping
            ? 2.0 * clippedHertzDampingRatio(std::min(a.restitutionNormal, b.restitutionNormal))
            : factor * betaN;
    return {effectiveYoung,
            effectiveShear,
            pairFriction(a, b),
            normalDamping,
            factor * betaT * stiffnessRatio,
            options.clipAttractiveNormalForce};
}

LinearSpringDashpot::Parameters LinearSpringDashpot::combine(const Material& a, const Material& b,
                                                             const LawOptions& options) {
    const double normalDamping =
        -2.0 * dampingRatioFromRestitution(std::min(a.restitutionNormal, b.restitutionNormal));
    const double tangentialDamping =
        options.tangentialDamping == TangentialDamping::TangentialRestitution
            ? -2.0 * dampingRatioFromRestitution(
                         std::min(a.restitutionTangential, b.restitutionTangential))
            : normalDamping;
    return {a.youngModulus,
            b.youngModulus,
            a.poissonRatio,
            b.poissonRatio,
            pairFriction(a, b),
            normalDamping,
            tangentialDamping,
            options.tangentialDamping == TangentialDamping::NormalDashpot,
            options.clipAttractiveNormalForce};
}

namespace {
template <class Variant, std::size_t... I>
std::vector<std::string> namesOf(std::index_sequence<I...>) {
    return {std::variant_alternative_t<I, Variant>::name...};
}

template <class Variant>
std::vector<std::string> namesOf() {
    return namesOf<Variant>(std::make_index_sequence<std::variant_size_v<Variant>>{});
}

template <class Variant, std::size_t I = 0>
Variant byName(std::string_view name, const char* field, const char* what) {
    if constexpr (I == std::variant_size_v<Variant>) {
        std::string known;
        for (const auto& n : namesOf<Variant>())
            known += (known.empty() ? "" : ", ") + n;
        throw std::invalid_argument(std::string(field) + " = \"" + std::string(name) +
                                    "\" is not a known " + what + "; allowed: " + known);
    } else {
        using Alternative = std::variant_alternative_t<I, Variant>;
        if (name == Alternative::name) return Alternative{};
        return byName<Variant, I + 1>(name, field, what);
    }
}

template <class Variant>
std::string nameOf(const Variant& v) {
    return std::visit([](const auto& x) { return std::string(std::decay_t<decltype(x)>::name); },
                      v);
}
}  // namespace

ContactLaw contactLawNamed(std::string_view name) {
    return byName<ContactLaw>(name, "contact_law", "law");
}

std::string contactLawName(const ContactLaw& law) {
    return nameOf(law);
}

std::vector<std::string> contactLawNames() {
    return namesOf<ContactLaw>();
}

TangentialModel tangentialModelNamed(std::string_view name) {
    return byName<TangentialModel>(name, "tangential_model", "tangential model");
}

std::string tangentialModelName(const TangentialModel& model) {
    return nameOf(model);
}

std::vector<std::string> tangentialModelNames() {
    return namesOf<TangentialModel>();
}

}  // namespace graincal

namespace graincal {

const std::vector<ContactProfile>& contactProfiles() {
    static const std::vector<ContactProfile> profiles = [] {
        LawOptions graincal;
        LawOptions yade;
        yade.clipAttractiveNormalForce = true;
        yade.slider = CoulombSlider::SpringOnTotalNormal;
        yade.wallContact = WallContact::Sphere;
        yade.restitutionAfterClipping = true;
        LawOptions liggghts;
        liggghts.tangentialDamping = TangentialDamping::NormalRestitution;
        liggghts.slider = CoulombSlider::SpringOnTotalNormal;
        return std::vector<ContactProfile>{
            {"graincal", TotalDisplacement<false>{}, graincal,
             "graincal's own law (SPEC 1): LAMMPS' mindlin tangential model "
             "(src/GRANULAR/gran_sub_mod_tangential.cpp) with the Coulomb limit on the elastic "
             "normal force"},
            {"yade", IncrementalForce<false>{}, yade,
             "Yade 2023.02: Law2_ScGeom_MindlinPhys_Mindlin and Ip2_FrictMat_FrictMat_MindlinPhys "
             "(pkg/dem/HertzMindlin.cpp), walls by Ig2_Box_Sphere_ScGeom "
             "(pkg/dem/Ig2_Box_Sphere_ScGeom.cpp)"},
            {"liggghts", TotalDisplacement<false>{}, liggghts,
             "LIGGGHTS-PUBLIC: pair gran model hertz tangential history "
             "(src/normal_model_hertz.h, src/tangential_model_history.h), fix wall/gran"},
        };
    }();
    return profiles;
}

const ContactProfile& contactProfileNamed(std::string_view name) {
    for (const ContactProfile& profile : contactProfiles())
        if (profile.name == name) return profile;
    std::string known;
    for (const auto& n : contactProfileNames())
        known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("profile = \"" + std::string(name) +
                                "\" is not a known contact-law profile; allowed: " + known);
}

std::vector<std::string> contactProfileNames() {
    std::vector<std::string> names;
    for (const ContactProfile& profile : contactProfiles())
        names.push_back(profile.name);
    return names;
}

}  // namespace graincal
