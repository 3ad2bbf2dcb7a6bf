// The campaign's dealings with the laboratory: every request goes through measure(), which
// answers from what is held before it asks, never asks for more new runs than the budget has
// left, and keeps the ledger; the initial design; what known() already verified; where the
// local search starts.

#include <algorithm>
#include <cmath>
#include <limits>

#include "campaign.hpp"
#include "graincal/calibration/design.hpp"

namespace graincal::calibration::detail {

MeasurementRequest Campaign::twinOf(const MeasurementRequest& r) const {
    MeasurementRequest twin = r;
    twin.confiningPa = secondStress();
    return twin;
}

bool Campaign::atReference(const MeasurementRequest& r) const {
    return r.test == MeasurementTest::Shear &&
           std::abs(r.confiningPa / reference() - 1.0) <= kSameStress;
}

void Campaign::pairStresses(std::vector<Measurement>& data) const {
    if (!pairsStresses()) return;
    const ModulusDefinition e50 = ModulusDefinition::Secant50;
    for (Measurement& m : data) {
        if (!atReference(m.request) || std::isfinite(m.response.stressExponent)) continue;
        const auto twin = std::find_if(data.begin(), data.end(), [&](const Measurement& t) {
            return t.request.seed == m.request.seed && t.request.fidelity == m.request.fidelity &&
                   sameParameters(t.request.parameters, m.request.parameters) &&
                   std::abs(t.request.confiningPa / secondStress() - 1.0) <= kSameStress;
        });
        if (twin == data.end() || !m.response.ok || !twin->response.ok) continue;
        m.response.stressExponent =
            pairedStressExponent(modulusOf(m.response, e50), m.request.confiningPa,
                                 modulusOf(twin->response, e50), twin->request.confiningPa);
    }
}

void Campaign::pairOedometers(std::vector<Measurement>& data) const {
    if (!pairsOedometer()) return;
    for (Measurement& m : data) {
        if (!atReference(m.request) || std::isfinite(m.response.oedometerModulusPa)) continue;
        const auto twin =
            std::find_if(oedometerData_.begin(), oedometerData_.end(), [&](const Measurement& t) {
                return t.request.seed == m.request.seed &&
                       t.request.fidelity == m.request.fidelity &&
                       sameParameters(t.request.parameters, m.request.parameters) &&
                       std::abs(t.request.confiningPa / reference() - 1.0) <= kSameStress;
            });
        if (twin == oedometerData_.end() || !m.response.ok || !twin->response.ok) continue;
        m.response.oedometerModulusPa = twin->response.oedometerModulusPa;
    }
}

std::vector<Measurement> Campaign::measure(const std::vector<MeasurementRequest>& requests) {
    // With an m target, every run at the reference stress goes with its twin at the second
    // stress on the same packing (both, or the reference run alone when the budget has room for
    // one run only: E50^ref still learns from it); with an E_oed^ref target, by its oedometer
    // twin as well (the same rule: all of them, or the reference run alone).
    const auto held = [&](const MeasurementRequest& r) -> const Measurement* {
        const std::vector<Measurement>& data = r.test == MeasurementTest::Oedometer ? oedometerData_
                                               : r.fidelity == Fidelity::Study      ? data_
                                                                                    : smallData_;
        const auto found = std::find_if(data.begin(), data.end(), [&](const Measurement& m) {
            return sameRequest(m.request, r);
        });
        return found == data.end() ? nullptr : &*found;
    };
    std::vector<MeasurementRequest> missing;
    const auto planned = [&](const MeasurementRequest& r) {
        return std::any_of(missing.begin(), missing.end(),
                           [&](const MeasurementRequest& q) { return sameRequest(q, r); });
    };
    for (const MeasurementRequest& r : requests) {
        std::vector<MeasurementRequest> needed;
        if (!held(r)) needed.push_back(r);
        if (pairsStresses() && atReference(r)) {
            const MeasurementRequest twin = twinOf(r);
            if (!held(twin) && !planned(twin)) needed.push_back(twin);
        }
        if (pairsOedometer() && atReference(r)) {
            MeasurementRequest oedometer = r;
            oedometer.test = MeasurementTest::Oedometer;
            if (!held(oedometer) && !planned(oedometer)) needed.push_back(oedometer);
        }
        const int room = remainingRuns() - static_cast<int>(missing.size());
        if (static_cast<int>(needed.size()) <= room) {
            missing.insert(missing.end(), needed.begin(), needed.end());
        } else if (room > 0 && !needed.empty() && sameRequest(needed.front(), r)) {
            missing.push_back(r);
        }
    }
    if (!missing.empty()) {
        std::vector<Measurement> fresh = laboratory_.measure(missing);
        const std::size_t returned = fresh.size();
        fresh.resize(missing.size());
        for (std::size_t i = 0; i < missing.size(); ++i) {
            Measurement& m = fresh[i];
            if (i >= returned) {  // a short answer: the missing ones count as failed runs
                m.response.ok = false;
                m.response.reason = "the laboratory returned no measurement";
            }
            m.request = missing[i];  // our own copy: later look-ups compare exactly
            const bool study = m.request.fidelity == Fidelity::Study;
            const bool oedometer = m.request.test == MeasurementTest::Oedometer;
            if (m.fromCache) {
                ++runsFromCache_;
            } else {
                ++runsUsed_;
                if (oedometer) ++oedometerRuns_;
                CalibrationResult::FidelitySpend& spend = study ? studySpend_ : smallSpend_;
                ++spend.runs;
                spend.seconds += m.seconds;
            }
            (oedometer ? oedometerData_ : study ? data_ : smallData_).push_back(m);
        }
        pairStresses(data_);
        pairStresses(smallData_);
        pairOedometers(data_);
        pairOedometers(smallData_);
    }
    std::vector<Measurement> answers;
    for (const MeasurementRequest& r : requests) {
        if (const Measurement* m = held(r)) answers.push_back(*m);
    }
    return answers;
}

// Points the laboratory already knows on as many packings as a verification uses (at the
// reference stress, inside the bounds) are verifications an earlier calibration paid for: the
// best of them is a candidate answer, and the search does not re-verify them.
void Campaign::adoptKnownVerifications() {
    std::vector<std::vector<Measurement>> groups;
    for (const Measurement& m : data_) {
        if (!m.response.ok || !space_.contains(m.request.parameters, 1e-6) ||
            !atReference(m.request))
            continue;
        auto group = std::find_if(groups.begin(), groups.end(), [&](const auto& g) {
            return sameParameters(g.front().request.parameters, m.request.parameters);
        });
        if (group == groups.end()) {
            groups.push_back({m});
        } else if (std::none_of(group->begin(), group->end(), [&](const Measurement& held) {
                       return held.request.seed == m.request.seed;
                   })) {
            group->push_back(m);
        }
    }
    for (std::vector<Measurement>& group : groups) {
        if (static_cast<int>(group.size()) < request_.budget.replicates) continue;
        const ParticleParameters parameters = group.front().request.parameters;
        verifications_.push_back(summarise(targets_, parameters, {}, std::move(group)));
        consider(verifications_.size() - 1);
    }
}

void Campaign::runInitialDesign() {
    const std::size_t free = space_.size();
    if (free == 0) return;
    const std::size_t needed = std::clamp<std::size_t>(free + 2, 3, 5);
    // Distinct points already measured inside the bounds, and whether each free parameter has
    // spread among them.
    std::vector<ParticleParameters> held;
    for (const auto* data : {&data_, &smallData_}) {
        for (const Measurement& m : *data) {
            if (!m.response.ok || !space_.contains(m.request.parameters, 1e-6)) continue;
            // With an m target, a point counts once it has a pair of stresses (m's data).
            if (pairsStresses() && !std::isfinite(m.response.stressExponent)) continue;
            // With an E_oed^ref target, once it has its oedometer twin.
            if (pairsOedometer() && !std::isfinite(m.response.oedometerModulusPa)) continue;
            if (std::none_of(held.begin(), held.end(), [&](const ParticleParameters& p) {
                    return sameParameters(p, m.request.parameters);
                }))
                held.push_back(m.request.parameters);
        }
    }
    bool spread = true;
    for (std::size_t k = 0; k < free; ++k) {
        double low = 1e300;
        double high = -1e300;
        for (const ParticleParameters& p : held) {
            const double u = space_.unit(p)[k];
            low = std::min(low, u);
            high = std::max(high, u);
        }
        spread = spread && high - low > 0.05;
    }
    std::size_t count = held.size() >= needed ? 0 : needed - held.size();
    if (!spread) count = std::max<std::size_t>(count, 2);
    const int room = std::max(0, request_.budget.maxRuns - request_.budget.replicates);
    count = std::min<std::size_t>(count, static_cast<std::size_t>(room));
    if (count == 0) return;

    // The maximin Latin hypercube among a few seeds: the one whose closest pair (its own points
    // and those already held) is farthest apart.
    std::vector<ParticleParameters> design;
    double bestSpacing = -1.0;
    for (std::uint64_t seed = 1; seed <= kDesignCandidates; ++seed) {
        std::vector<ParticleParameters> candidate =
            latinHypercube(static_cast<int>(count), request_.bounds, seed);
        std::vector<std::vector<double>> points;
        for (const ParticleParameters& p : held)
            points.push_back(space_.unit(p));
        for (const ParticleParameters& p : candidate)
            points.push_back(space_.unit(p));
        double spacing = 1e300;
        for (std::size_t i = held.size(); i < points.size(); ++i) {
            for (std::size_t j = 0; j < i; ++j) {
                double d2 = 0.0;
                for (std::size_t k = 0; k < free; ++k)
                    d2 += (points[i][k] - points[j][k]) * (points[i][k] - points[j][k]);
                spacing = std::min(spacing, d2);
            }
        }
        if (spacing > bestSpacing) {
            bestSpacing = spacing;
            design = std::move(candidate);
        }
    }
    report("initial design");
    // With the small sample allowed, the design explores on it (about a quarter of the cost):
    // the study size's runs go where the model then decides.
    std::vector<MeasurementRequest> requests;
    for (const ParticleParameters& p : design)
        requests.push_back({p, reference(), 1, lowFidelity_ ? Fidelity::Small : Fidelity::Study});
    measure(requests);
}

std::vector<ParticleParameters> Campaign::searchStarts() const {
    std::vector<ParticleParameters> starts;
    if (best_) starts.push_back(verifications_[*best_].parameters);
    // The measured point (inside the bounds, at the reference stress) closest to the targets.
    std::optional<ParticleParameters> closest;
    double closestError = std::numeric_limits<double>::infinity();
    for (const Measurement& m : data_) {
        if (!m.response.ok || !space_.contains(m.request.parameters, 1e-6) ||
            !atReference(m.request))
            continue;
        std::vector<double> values;
        for (const TargetSpec& t : targets_) {
            const std::optional<double> v = observedValue(t, m.response);
            if (!v) break;
            values.push_back(*v);
        }
        if (values.size() != targets_.size()) continue;
        const double e = weightedError(targets_, values);
        if (e < closestError) {
            closestError = e;
            closest = m.request.parameters;
        }
    }
    if (closest) starts.push_back(*closest);
    return starts;
}

}  // namespace graincal::calibration::detail
