#include "graincal/lab/packability.hpp"

#include "graincal/lab/lab_spec.hpp"
#include "graincal/lab/packing.hpp"

#include <cmath>
#include <sstream>

namespace graincal::service {

std::optional<Unpackable> knownUnpackable(const nlohmann::json& canonicalLabSpec,
                                          const std::vector<std::uint64_t>& seeds,
                                          db::Store& store) {
    const detail::LabPlan plan = detail::readLabSpec(canonicalLabSpec);
    const auto& spec = plan.packing;
    if (plan.packingFile || spec.relativeDensity || spec.generationFriction) return std::nullopt;
    const auto trials = store.packingTrials(db::hashSpec(plan.relationKey.dump()), 10000);
    const double loosestDeg = degrees(lab::loosestFriction());
    for (const std::uint64_t seed : seeds) {
        double densest = NAN, loosest = NAN;
        for (const auto& t : trials) {
            if (t.seed != std::int64_t(seed)) continue;
            // The ends of the search: the densest at no friction, the loosest at its top.
            if (std::abs(t.generationFrictionDeg) < 1e-6)
                densest = std::isnan(densest) ? t.porosity : std::min(densest, t.porosity);
            if (std::abs(t.generationFrictionDeg - loosestDeg) < 1e-6)
                loosest = std::isnan(loosest) ? t.porosity : std::max(loosest, t.porosity);
        }
        const double tolerance = spec.porosityTolerance;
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

}  // namespace graincal::service
