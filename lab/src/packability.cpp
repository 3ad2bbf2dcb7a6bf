#include "graincal/lab/packability.hpp"

#include "graincal/contract/lab_spec_table.hpp"
#include "graincal/lab/lab_spec.hpp"
#include "graincal/lab/packing.hpp"

#include <cmath>
#include <sstream>

namespace graincal::lab {

std::optional<Unpackable> knownUnpackable(const nlohmann::json& canonicalLabSpec,
                                          const std::vector<std::uint64_t>& seeds,
                                          db::Store& store) {
    const detail::LabPlan plan = detail::readLabSpec(canonicalLabSpec);
    const auto& spec = plan.packing;
    if (plan.packingFile || spec.relativeDensity || spec.generationFriction) return std::nullopt;
    const auto trials = store.packingTrials(db::hashSpec(plan.relationKey.dump()), 10000);
    const double loosestDeg = degrees(lab::loosestFriction());
    const double tolerance = spec.porosityTolerance;
    for (const std::uint64_t seed : seeds) {
        double densest = NAN, loosest = NAN;
        for (const auto& t : trials) {
            if (t.seed != std::int64_t(seed)) continue;
            // A trial that reached its own target stopped there: it says nothing of how dense
            // or loose the grains go (at 15 x 30 mm, seed 1 stopped at 0.1835 for a target of
            // 0.185 and reached 0.1806 for 0.18, both at no friction).
            if (std::abs(t.porosity - t.targetPorosity) <= tolerance) continue;
            // The ends of the search: the densest at no friction, the loosest at its top.
            if (std::abs(t.generationFrictionDeg) < 1e-6)
                densest = std::isnan(densest) ? t.porosity : std::min(densest, t.porosity);
            if (std::abs(t.generationFrictionDeg - loosestDeg) < 1e-6)
                loosest = std::isnan(loosest) ? t.porosity : std::max(loosest, t.porosity);
        }
        const bool denser = !std::isnan(densest) && spec.porosity < densest - tolerance;
        const bool looser = !std::isnan(loosest) && spec.porosity > loosest + tolerance;
        if (!denser && !looser) continue;
        Unpackable out{seed, spec.porosity, tolerance, densest, loosest, {}};
        std::ostringstream message;
        message.precision(4);
        message << "porosity " << spec.porosity << " cannot be packed in this sample on seed "
                << seed << ": its grains pack ";
        if (denser)
            message << "no denser than " << densest;
        else
            message << "no looser than " << loosest;
        message << " (measured" << (std::isnan(densest) || std::isnan(loosest) ? "" : ", range ");
        if (!std::isnan(densest) && !std::isnan(loosest)) message << densest << " to " << loosest;
        message << "); accepted: a porosity within " << tolerance << " of that range, or "
                << "relative_density in [0, 1], which each seed packs to";
        out.message = message.str();
        return out;
    }
    return std::nullopt;
}

bool asksPorosity(const nlohmann::json& canonicalLabSpec) {
    const detail::LabPlan plan = detail::readLabSpec(canonicalLabSpec);
    return !plan.packingFile && !plan.packing.relativeDensity && !plan.packing.generationFriction;
}

namespace {

// The part of `given` (at `pointer`) that the variant has, by the lab spec's table.
nlohmann::json keptFor(const nlohmann::json& given, const std::string& pointer,
                       const contract::detail::Variant& variant) {
    nlohmann::json kept = nlohmann::json::object();
    for (const auto& [key, value] : given.items()) {
        const std::string at = pointer + "/" + key;
        const contract::detail::FieldRow* row = nullptr;
        for (const auto& r : contract::detail::labSpecTable().rows)
            if (r.pointer == at && r.where.covers(variant)) row = &r;
        if (!row) continue;
        if (row->type == contract::detail::FieldType::object && value.is_object()) {
            nlohmann::json inner = keptFor(value, at, variant);
            if (!inner.empty()) kept[key] = std::move(inner);
        } else {
            kept[key] = value;
        }
    }
    return kept;
}

}  // namespace

nlohmann::json packingTestOf(const nlohmann::json& canonicalLabSpec, std::uint64_t seed) {
    const contract::detail::Variant variant{"packing",
                                            canonicalLabSpec.value("mode", std::string())};
    nlohmann::json spec = keptFor(canonicalLabSpec, "", variant);
    spec["test"] = "packing";
    spec["sample"]["seed"] = seed;
    return spec;
}

}  // namespace graincal::lab
