#include "graincal/lab/runner.hpp"

#include "graincal/engine/version.hpp"
#include "graincal/interpretation/interpretation_version.hpp"
#include "graincal/lab/lab_spec.hpp"
#include "graincal/lab/packing_source.hpp"
#include "graincal/lab/report.hpp"
#include "graincal/store/store.hpp"

#include <chrono>
#include <sstream>

namespace graincal::lab {

using nlohmann::json;

std::string engineVersion() {
    return kEngineVersion;
}

std::string interpretationVersion() {
    return interpretation::kInterpretationVersion;
}

// The canonical form leaves numerics.threads out (lab_spec.cpp): specs that differ only in the
// thread count share one cache entry. runLab reads the count from the spec it is given, so a spec
// run as given (graincal run) runs on its threads, a stored canonical one on one.
json canonicalLabSpec(const json& spec) {
    return detail::readLabSpec(spec).canonical;
}

std::string testKind(const json& canonicalSpec) {
    return canonicalSpec.at("test");
}

namespace {

using Clock = std::chrono::steady_clock;

/// Maps the engine's progress of one phase onto the whole run, with an ETA from the pace so far.
class ProgressReporter {
  public:
    ProgressReporter(const LabHooks& hooks, Clock::time_point start)
        : hooks_(hooks), start_(start) {}

    lab::RunControl control(double from, double to) const {
        lab::RunControl c;
        c.cancelled = hooks_.cancelled;
        if (hooks_.progress)
            c.progress = [this, from, to](const lab::Progress& p) {
                LabProgress out;
                out.phase = p.phase;
                const double fraction = from + (to - from) * std::clamp(p.fraction, 0.0, 1.0);
                out.percent = 100.0 * fraction;
                const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
                out.etaSeconds = fraction > 0.02 ? elapsed * (1 - fraction) / fraction : -1.0;
                out.axialStrain = p.axialStrain;
                hooks_.progress(out);
            };
        return c;
    }

  private:
    const LabHooks& hooks_;
    Clock::time_point start_;
};

}  // namespace

json runLab(const json& spec, const LabHooks& hooks) {
    const auto start = Clock::now();
    detail::LabPlan plan = detail::readLabSpec(spec);
    plan.shear.snapshotStrains = hooks.snapshotStrains;
    const ProgressReporter reporter(hooks, start);
    json result = {{"test", plan.test},
                   {"engine_version", engineVersion()},
                   {"interpretation_version", interpretationVersion()},
                   {"spec", plan.canonical},
                   {"status", "ok"},
                   {"reason", ""}};
    auto finish = [&](json& r) -> json& {
        r["wall_seconds"] = std::chrono::duration<double>(Clock::now() - start).count();
        return r;
    };
    try {
        std::string source;
        double testStart = 0.0;
        testStart = plan.test == "packing" ? 1.0 : 0.25;
        const lab::Packing packing =
            detail::obtainPacking(plan, hooks, reporter.control(0.0, testStart), source);
        if (source.rfind("generated", 0) != 0) testStart = 0.0;
        result["packing"] = detail::packingReport(packing, source);
        const auto control = reporter.control(testStart, 1.0);
        if (plan.test == "oedometer") {
            const auto r = lab::runOedometer(packing, plan.oedometer, control, hooks.snapshot);
            result.update(detail::oedometerReport(r));
            result["steps"] = r.steps;
            if (!r.ok) {
                result["status"] = hooks.cancelled && hooks.cancelled() ? "cancelled" : "failed";
                result["reason"] = r.reason;
            }
        } else if (plan.test == "biaxial" || plan.test == "triaxial") {
            const auto r = lab::runShearTest(packing, plan.shear, control, hooks.snapshot);
            result.update(detail::shearReport(r, plan.mode == lab::Mode::PlaneStrain));
            if (!r.ok) {
                result["status"] = hooks.cancelled && hooks.cancelled() ? "cancelled" : "failed";
                result["reason"] = r.reason;
            }
        }
    } catch (const lab::PorosityOutOfRange& e) {
        result["status"] = "failed";
        result["reason"] = e.what();
        result["reason_code"] = lab::PorosityOutOfRange::code;
        result["porosity_range"] = {
            {"target", e.target}, {"densest", e.densest}, {"loosest", e.loosest}};
    } catch (const lab::LabError& e) {
        result["status"] = hooks.cancelled && hooks.cancelled() ? "cancelled" : "failed";
        result["reason"] = e.what();
    } catch (const InvalidParameter& e) {
        result["status"] = "failed";
        result["reason"] = e.what();
    }
    return finish(result);
}

}  // namespace graincal::lab
