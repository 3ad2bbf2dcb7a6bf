#include "graincal/lab/shear_test.hpp"

#include "graincal/lab/sample.hpp"
#include "unload_reload_loop.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

namespace graincal::lab {

void ShearTestSpec::validate() const {
    conditions.validate();
    validateStresses(confiningPa, "confining_kPa", "at least one stress");
    if (!(axialStrainMax > 0 && axialStrainMax <= 0.6))
        throw InvalidParameter("axial_strain_max", "(0, 0.6]", axialStrainMax);
    if (strainRate && !(*strainRate > 0 && std::isfinite(*strainRate)))
        throw InvalidParameter("strain_rate_per_s", "(0, inf) 1/s", *strainRate);
    if (!(inertialNumberMax > 0 && inertialNumberMax <= 0.1))
        throw InvalidParameter("inertial_number_max", "(0, 0.1]", inertialNumberMax);
    if (peakInertialNumber &&
        !(*peakInertialNumber > 0 && *peakInertialNumber <= inertialNumberMax))
        throw InvalidParameter("peak_inertial_number", "(0, inertial_number_max]",
                               *peakInertialNumber);
    if (kineticElasticMax && !(*kineticElasticMax > 0 && std::isfinite(*kineticElasticMax)))
        throw InvalidParameter("kinetic_elastic_max", "(0, inf)", *kineticElasticMax);
    if (stressDropMax && !(*stressDropMax > 0 && std::isfinite(*stressDropMax)))
        throw InvalidParameter("stress_drop_max", "(0, inf)", *stressDropMax);
    if (!(slowestRateFraction > 0 && slowestRateFraction <= 1))
        throw InvalidParameter("slowest_rate_fraction", "(0, 1]", slowestRateFraction);
    if (!(recordEvery > 0 && recordEvery <= axialStrainMax))
        throw InvalidParameter("record_every_strain", "(0, axial_strain_max]", recordEvery);
    for (const double s : snapshotStrains)
        if (!(s >= 0 && s <= axialStrainMax))
            throw InvalidParameter("snapshots_at_strain", "[0, axial_strain_max]", s);
    if (unloadReloadAtPeakFraction &&
        !(*unloadReloadAtPeakFraction > 0 && *unloadReloadAtPeakFraction < 1))
        throw InvalidParameter("unload_reload_at_peak_fraction", "(0, 1)",
                               *unloadReloadAtPeakFraction);
}

namespace {

template <int D>
double volume(const Simulation<D>& sim) {
    double v = 1.0;
    for (int a = 0; a < D; ++a)
        v *= sim.extent(a);
    return v;
}

/// Kinetic energy of the grains less that of the mass-weighted least-squares affine velocity
/// field v ≈ c + L (x − x̄): the motion the walls impose carries kinetic energy that grows with
/// the sample's size at a given rate and says nothing about equilibrium; what is left (rotations
/// included) is the grains' own agitation.
template <int D>
double nonAffineKineticEnergy(const Simulation<D>& sim) {
    using Vec = typename Space<D>::Vec;
    using Matrix = Eigen::Matrix<double, D, D>;
    const auto& p = sim.particles();
    double mass = 0.0;
    Vec centre = Vec::Zero(), momentum = Vec::Zero();
    for (std::size_t i = 0; i < p.size(); ++i) {
        mass += p.mass[i];
        centre += p.mass[i] * p.position[i];
        momentum += p.mass[i] * p.velocity[i];
    }
    if (!(mass > 0)) return 0.0;
    centre /= mass;
    Matrix spread = Matrix::Zero(), moment = Matrix::Zero();  // Σ m r rᵀ, Σ m v rᵀ
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec r = p.position[i] - centre;
        spread += p.mass[i] * r * r.transpose();
        moment += p.mass[i] * p.velocity[i] * r.transpose();
    }
    // Least squares: L spread = moment; the fitted field's energy is ½(|P|²/M + tr(L spread Lᵀ)),
    // and by orthogonality the rest of the kinetic energy is the residual's.
    const Matrix gradient = spread.ldlt().solve(moment.transpose()).transpose();
    const double affine =
        0.5 * (momentum.squaredNorm() / mass + (gradient * spread * gradient.transpose()).trace());
    return std::max(0.0, sim.kineticEnergy() - affine);
}

/// The rate control's factor on the ceiling. A check that finds the grains agitated (or q
/// dropping) halves it, down to the floor, then waits two checks for the halving to show before
/// it may halve again; checks that find them calm (the ratio below half its limit, q not
/// dropping) for four checks in a row raise it by √2, up to 1. Halving fast and climbing slowly
/// keeps the rate from oscillating about the limit.
class Pace {
  public:
    explicit Pace(const ShearTestSpec& spec)
        : kineticElasticMax_(spec.kineticElasticMax),
          stressDropMax_(spec.stressDropMax),
          floor_(spec.slowestRateFraction) {}

    bool watching() const { return kineticElasticMax_ || stressDropMax_; }
    double fraction() const { return fraction_; }
    int slowdowns() const { return slowdowns_; }

    /// One check; true when the factor changed.
    bool check(double kineticElasticRatio, double deviatorPa, double confiningPa) {
        const bool agitated = kineticElasticMax_ && kineticElasticRatio > *kineticElasticMax_;
        const bool slipping = stressDropMax_ && previousDeviator_ &&
                              *previousDeviator_ - deviatorPa > *stressDropMax_ * confiningPa;
        previousDeviator_ = deviatorPa;
        if (agitated || slipping) {
            calm_ = 0;
            if (wait_ > 0) {
                --wait_;
                return false;
            }
            if (fraction_ <= floor_) return false;
            fraction_ = std::max(floor_, 0.5 * fraction_);
            ++slowdowns_;
            wait_ = 2;
            return true;
        }
        wait_ = std::max(0, wait_ - 1);
        const bool calm = !kineticElasticMax_ || kineticElasticRatio < 0.5 * *kineticElasticMax_;
        calm_ = calm ? calm_ + 1 : 0;
        if (calm_ < calmChecks || fraction_ >= 1.0) return false;
        calm_ = 0;
        fraction_ = std::min(1.0, fraction_ * std::sqrt(2.0));
        return true;
    }

  private:
    static constexpr int calmChecks = 4;
    std::optional<double> kineticElasticMax_, stressDropMax_;
    double floor_;
    double fraction_ = 1.0;
    std::optional<double> previousDeviator_;
    int calm_ = 0, wait_ = 0, slowdowns_ = 0;
};

/// The shear's base rate (see the header): the peak's rate from the start until the peak has
/// passed, then eased up to the ceiling. Its decision is taken at the records, from the recorded
/// curve; until then the run is, step for step, the one at the peak's rate throughout.
class PeakSchedule {
  public:
    /// `slowRate` == `ceiling`: off. `easeSteps`: the steps the change of rate is eased over.
    PeakSchedule(double slowRate, double ceiling, double axialStrainMax, std::int64_t easeSteps)
        : slowRate_(slowRate),
          ceiling_(ceiling),
          slowUntilAtMost_(kSlowOfTest * axialStrainMax),
          easeSteps_(easeSteps),
          phase_(slowRate < ceiling ? Phase::Slow : Phase::Off) {}

    double rate(std::int64_t step) const {
        if (phase_ == Phase::Off) return ceiling_;
        if (phase_ == Phase::Slow) return slowRate_;
        const double t = std::min(
            1.0, double(step - easeStart_) / double(std::max<std::int64_t>(easeSteps_, 1)));
        return slowRate_ + (ceiling_ - slowRate_) * 0.5 * (1.0 - std::cos(std::numbers::pi * t));
    }

    /// The most steps to run before the rate is looked at again.
    std::int64_t chunkLimit(std::int64_t step) const {
        const bool easing = phase_ == Phase::Passed && step - easeStart_ < easeSteps_;
        return easing ? std::max<std::int64_t>(1, easeSteps_ / 16) : 500;
    }

    /// Each record of the monotonic curve.
    void observe(double strain, double deviatorPa, std::int64_t step) {
        if (phase_ != Phase::Slow) return;
        if (deviatorPa > highest_) {
            highest_ = deviatorPa;
            strainAtHighest_ = strain;
        }
        const bool passed = strain >= strainAtHighest_ + kPastPeakStrain &&
                            deviatorPa <= (1 - kPastPeakDrop) * highest_;
        const bool tooLong = strain >= slowUntilAtMost_;
        if (!passed && !tooLong) return;
        phase_ = Phase::Passed;
        part_.toStrain = strain;
        part_.endedBecause = passed ? "peak_passed" : "slow_strain_limit";
        easeStart_ = step;
    }

    /// The slow part, for the stage.
    std::optional<PeakRatePart> part() const {
        if (phase_ == Phase::Off) return std::nullopt;
        auto part = part_;
        part.strainRate = slowRate_;
        return part;
    }

  private:
    enum class Phase { Off, Slow, Passed };
    // Stick-slip sets up local maxima before the peak, each followed by a drop of a few percent:
    // the highest q must stand for 2 % axial strain with q 5 % below it. At most 40 % of the
    // test slow: with the unload-reload loop's steps, at most twice the steps of the ceiling.
    static constexpr double kPastPeakStrain = 0.02, kPastPeakDrop = 0.05;
    static constexpr double kSlowOfTest = 0.4;

    double slowRate_, ceiling_, slowUntilAtMost_;
    std::int64_t easeSteps_;
    Phase phase_;
    double highest_ = 0.0, strainAtHighest_ = 0.0;
    std::int64_t easeStart_ = 0;
    PeakRatePart part_;
};

template <int D>
ShearStage shear(const Packing& packing, const ShearTestSpec& spec, double confining,
                 const RunControl& control, const SnapshotSink& snapshots, double startFraction,
                 double fractionSpan) {
    using Vec = typename Space<D>::Vec;
    constexpr int axial = D - 1;
    ShearStage stage;
    stage.confiningPa = confining;
    auto sample = buildSample<D>(packing, spec.conditions, Vec::Zero());
    auto& sim = sample.sim;
    const double density = spec.conditions.material.density;
    const double meanDiameter = packing.meanDiameter();
    const double kPa = confining * 1e-3;

    // 1. Isotropic stage.
    for (int a = 0; a < D; ++a) {
        const auto servo = sample.servoFor(confining, spec.conditions, meanDiameter, a);
        sim.setWallStressGoal(sample.lower[a], confining, servo);
        sim.setWallStressGoal(sample.upper[a], confining, servo);
    }
    std::ostringstream isoPhase;
    isoPhase << "isotropic " << kPa << " kPa";
    control.report({isoPhase.str(), startFraction});
    const auto settled =
        settle(sample, spec.conditions.unbalancedForceLimit, spec.conditions.stressTolerance,
               spec.conditions.maxStepsPerStage, control);
    stage.isotropicSteps = settled.steps;
    if (!sim.failed() && !settled.reached) {
        std::ostringstream out;
        out << "no isotropic equilibrium at " << kPa << " kPa after " << settled.steps
            << " steps (unbalanced force " << settled.unbalancedForce << ", a wall off by "
            << settled.worstStressError * 100 << " %)";
        sim.fail(FailureKind::NoEquilibrium, out.str());
    }
    if (sim.failed()) {
        stage.ok = false;
        stage.reason = sim.failure()->message;
        return stage;
    }
    const auto isotropic = sim.summary();
    stage.isotropicPorosity = sim.porosity();
    stage.isotropicCoordinationNumber = isotropic.coordinationNumber;
    std::optional<Sample<D>> loopStart;
    if (spec.unloadReloadAtPeakFraction) loopStart.emplace(sample);

    // 2. Shear, the axial strain rate at most the ceiling.
    const double rate =
        spec.strainRate ? *spec.strainRate
                        : spec.inertialNumberMax / (meanDiameter * std::sqrt(density / confining));
    stage.strainRate = rate;
    const double height0 = sim.extent(axial);
    std::array<double, D> extent0{};
    for (int a = 0; a < D; ++a)
        extent0[a] = sim.extent(a);
    const double volume0 = volume(sim);
    // The rate control's factor on the ceiling, and the slow part to the peak (see the header);
    // a given strain rate is fixed.
    Pace pace(spec);
    const double slowRate =
        spec.peakInertialNumber && !spec.strainRate
            ? *spec.peakInertialNumber / (meanDiameter * std::sqrt(density / confining))
            : rate;
    PeakSchedule peakSchedule(slowRate, rate, spec.axialStrainMax,
                              reversalEaseSteps(height0, meanDiameter));
    // The first strains are where the initial modulus is read, and at the full rate a stress
    // wave would still be crossing the sample: start at a tenth of the rate and reach it at 1 %.
    auto rateAt = [&](double strain) {
        return peakSchedule.rate(sim.steps()) * pace.fraction() *
               std::clamp(strain / 0.01, 0.1, 1.0);
    };
    stage.minStrainRate = rate;
    auto driveWalls = [&](double strain) {
        sim.setWallVelocity(sample.lower[axial], 0.5 * rateAt(strain) * height0);
        sim.setWallVelocity(sample.upper[axial], -0.5 * rateAt(strain) * height0);
    };
    driveWalls(0.0);
    if (spec.gravity) {
        Vec g = Vec::Zero();
        g[axial] = -9.81;
        sim.setGravity(g);
    }
    const std::int64_t shearStart = sim.steps();
    double lastRecordStrain = 0.0, lastRecordTime = sim.time();
    auto record = [&](double strain) {
        const auto state = sim.summary();
        ShearRecord r;
        r.axialStrain = strain;
        double lateral = 0.0, sigma3 = 0.0;
        for (int a = 0; a < axial; ++a) {
            lateral += 1.0 - sim.extent(a) / extent0[a];
            sigma3 += sample.stress(a);
        }
        r.lateralStrain = lateral / axial;
        r.sigma3Pa = sigma3 / axial;
        r.sigma1Pa = sample.stress(axial);
        r.deviatorPa = r.sigma1Pa - r.sigma3Pa;
        r.volumetricStrain = 1.0 - volume(sim) / volume0;
        r.porosity = sim.porosity();
        r.coordinationNumber = state.coordinationNumber;
        r.unbalancedForce = state.unbalancedForce;
        // The mean rate since the last record: the walls move at the rate, so Δε/Δt is it.
        const double elapsed = sim.time() - lastRecordTime;
        r.strainRate = elapsed > 0 ? (strain - lastRecordStrain) / elapsed : rateAt(strain);
        lastRecordStrain = strain;
        lastRecordTime = sim.time();
        const double mean = (r.sigma1Pa + (D - 1) * r.sigma3Pa) / D;
        r.inertialNumber = r.strainRate * meanDiameter * std::sqrt(density / std::max(mean, 1e-9));
        const double elastic = sim.elasticEnergy();
        r.kineticElasticRatio = elastic > 0 ? state.kineticEnergy / elastic : 0.0;
        r.nonAffineKineticElasticRatio = elastic > 0 ? nonAffineKineticEnergy(sim) / elastic : 0.0;
        stage.maxInertialNumber = std::max(stage.maxInertialNumber, r.inertialNumber);
        stage.maxKineticElasticRatio =
            std::max(stage.maxKineticElasticRatio, r.kineticElasticRatio);
        stage.curve.push_back(r);
        peakSchedule.observe(strain, r.deviatorPa, sim.steps());
    };
    std::vector<double> pendingSnapshots = spec.snapshotStrains;
    std::sort(pendingSnapshots.begin(), pendingSnapshots.end());
    auto takeDueSnapshots = [&](double strain) {
        while (!pendingSnapshots.empty() && pendingSnapshots.front() <= strain + 1e-12) {
            if (snapshots) {
                std::ostringstream label;
                label << (D == 2 ? "biaxial_" : "triaxial_") << kPa << "kPa_strain_"
                      << pendingSnapshots.front();
                snapshots(takeSnapshot(sim, label.str()));
            }
            pendingSnapshots.erase(pendingSnapshots.begin());
        }
    };
    // Ten times denser over the first four intervals: the initial tangent modulus is read there.
    const double fine = 0.1 * spec.recordEvery, fineUntil = 4 * spec.recordEvery;
    auto interval = [&](double strain) { return strain < fineUntil ? fine : spec.recordEvery; };
    record(0.0);
    takeDueSnapshots(0.0);
    double nextRecord = fine;
    std::ostringstream shearPhase;
    shearPhase << "shear " << kPa << " kPa";
    // A record every so much strain, and also whenever q has risen 5 % of σ_c above the highest
    // recorded: stiff grains reach their peak within a few hundredths of a percent, and the
    // initial modulus must still be read from several points on the way up. (Only rises count:
    // the stick-slip after the peak would otherwise trigger records all the time.)
    const double stressStep = 0.05 * confining;
    auto deviator = [&] {
        double sigma3 = 0.0;
        for (int a = 0; a < axial; ++a)
            sigma3 += sample.stress(a);
        return sample.stress(axial) - sigma3 / axial;
    };
    double highestDeviator = 0.0;
    // The rate control checks every half grain-rearrangement time t = d √(ρ/σ_c) (I = ε̇ t).
    const double rearrangementTime = meanDiameter * std::sqrt(density / confining);
    double lastCheck = sim.time();
    for (;;) {
        const double strain = 1.0 - sim.extent(axial) / height0;
        const double q = deviator();
        if (strain >= nextRecord - 1e-12 || strain >= spec.axialStrainMax ||
            q >= highestDeviator + stressStep) {
            record(strain);
            highestDeviator = std::max(highestDeviator, q);
            while (nextRecord <= strain + 1e-12)
                nextRecord += interval(nextRecord);
            control.report(
                {shearPhase.str(),
                 startFraction + fractionSpan * (0.1 + 0.9 * strain / spec.axialStrainMax),
                 strain});
        }
        takeDueSnapshots(strain);
        if (strain >= spec.axialStrainMax || sim.failed()) break;
        if (cancelIfRequested(sim, control)) break;
        if (pace.watching() && sim.time() - lastCheck >= 0.5 * rearrangementTime) {
            lastCheck = sim.time();
            const double elastic = sim.elasticEnergy();
            const double ratio = elastic > 0 ? nonAffineKineticEnergy(sim) / elastic : 0.0;
            if (pace.check(ratio, q, confining))
                stage.minStrainRate = std::min(stage.minStrainRate, rate * pace.fraction());
        }
        // Steps to the next strain record, in chunks short enough to see q move.
        driveWalls(strain);
        const double toNext = std::max(0.0, std::min(nextRecord, spec.axialStrainMax) - strain);
        const auto steps = std::int64_t(std::ceil(toNext / (rateAt(strain) * sim.timeStep())));
        sim.run(std::clamp<std::int64_t>(steps, 1, peakSchedule.chunkLimit(sim.steps())));
    }
    stage.slowdowns = pace.slowdowns();
    stage.peakRate = peakSchedule.part();
    stage.shearSteps = sim.steps() - shearStart;
    stage.timeStep = sim.timeStep();
    if (loopStart && !sim.failed()) {
        double peak = 0.0;
        for (const auto& r : stage.curve)
            peak = std::max(peak, r.deviatorPa);
        std::ostringstream loopPhase;
        loopPhase << "unload-reload " << kPa << " kPa";
        control.report({loopPhase.str(), startFraction + fractionSpan});
        stage.unloadReload =
            runUnloadReloadLoop(std::move(*loopStart),
                                {*spec.unloadReloadAtPeakFraction, peak, rate, spec.axialStrainMax,
                                 spec.gravity, meanDiameter, density},
                                control);
        if (control.stopRequested()) sim.fail(FailureKind::Cancelled, "cancelled on request");
    }
    if (sim.failed()) {
        stage.ok = false;
        std::ostringstream out;
        out << "at " << kPa << " kPa, axial strain " << stage.curve.back().axialStrain << ": "
            << sim.failure()->message;
        stage.reason = out.str();
    }
    return stage;
}

}  // namespace

ShearTestResult runShearTest(const Packing& packing, const ShearTestSpec& spec,
                             const RunControl& control, const SnapshotSink& snapshots) {
    spec.validate();
    ShearTestResult result;
    const double span = 1.0 / double(spec.confiningPa.size());
    for (std::size_t k = 0; k < spec.confiningPa.size(); ++k) {
        if (control.stopRequested()) {
            result.ok = false;
            result.reason = "cancelled on request";
            break;
        }
        auto stage = packing.mode == Mode::PlaneStrain
                         ? shear<2>(packing, spec, spec.confiningPa[k], control, snapshots,
                                    double(k) * span, span)
                         : shear<3>(packing, spec, spec.confiningPa[k], control, snapshots,
                                    double(k) * span, span);
        if (!stage.ok && result.ok) {
            result.ok = false;
            result.reason = stage.reason;
        }
        result.stages.push_back(std::move(stage));
    }
    control.report({"done", 1.0});
    return result;
}

}  // namespace graincal::lab
