#pragma once
// Calibration: find particle parameters (interparticle friction φ_μ, particle modulus E_p,
// particle Poisson's ratio ν_p, rolling resistance μ_r) whose virtual tests reproduce the
// macroscopic properties of a soil (SPEC §4).
//
// The optimizer never runs a simulation itself: it asks a VirtualLaboratory — "run or fetch
// these tests" — which the service implements with its cache and worker pool. So the same
// algorithm runs against a synthetic micro→macro model in the tests and against DEM in the
// product, and every DEM run it causes is stored and reused.
//
// Method (surrogate-assisted inverse design, verified by DEM):
//  1. Data: what the laboratory already knows (known()) — a point it knows on `replicates` seeds
//     at the reference stress counts as verified, and ends the calibration at once if it meets
//     every target — plus, when that is too little to fit
//     (fewer than clamp(d + 2, 3, 5) distinct parameter points inside the bounds for d free
//     parameters, or no spread in a free parameter), a small maximin Latin hypercube over the
//     bounds (E_p in log space), one packing seed, at the reference confining stress.
//  2. Surrogate, one per target, physics-informed so that a handful of runs suffice. Dimensional
//     analysis of Hertzian contacts says every dimensionless response (friction, ν, E/E_p)
//     depends on the particle parameters and on σ_c/E_p only; the trend of each target is a
//     Bayesian (ridge) linear regression in
//         1,  s = φ_μ/(φ_μ + h),  L = ln(σ_c/E_p),  ν_p − 0.25,  t = μ_r/(μ_r + 0.1)
//     with priors taken from the study (SPEC §3): peak friction saturates like its eq. 4.17
//     (h = c/d = 29.07°, gain b/d = 47.3°, i.e. 40.6° at 89°), residual friction like eq. 4.18
//     (h = 4.27°); the soil modulus is modelled as ln(E/E_p) = … + m L, i.e.
//     E ∝ E_p^(1−m) σ_c^m, with prior m = 1/3 ± 0.15 (Hertz) that data with spread in E_p
//     override; ν falls with φ_μ. h is re-fitted (1-D search, log-normal prior) once four
//     distinct φ_μ have been run. The trend's residuals are then interpolated by a Gaussian
//     process (squared-exponential kernel, length 1 in units of 30° of φ_μ, a decade of σ_c/E_p,
//     0.25 of ν_p and 0.1 of μ_r; nugget = the pooled replicate variance), so the surrogate
//     reproduces what DEM verified wherever it verified it, and the trend extrapolates elsewhere.
//  3. Search: the weighted normalised error J = Σ w_t ρ(e_t) (e_t = error / tolerance, for E
//     ln(E/E_target)/ln(1 + tol); ρ(e) = e², linear beyond three tolerances so that a target out
//     of reach cannot drag the others far) is minimised over the surrogate with NLopt, DIRECT-L
//     over the bounds (φ_μ, ln E_p, ν_p, μ_r scaled to [0, 1]) then BOBYQA (Nelder–Mead in 1-D)
//     from the global best and the best points seen so far. A tiny penalty prefers μ_r small
//     (rolling resistance only as much as needed) and the centre of the bounds for parameters no
//     target pins down.
//  4. Verification: DEM at the answer on `replicates` seeds; the results join the data, the
//     surrogate is refitted and the search repeated, until every target is within tolerance on
//     the replicate mean (Converged), the runs or seconds are spent, or the answer stops moving
//     (the next answer would change no target by more than a quarter of its tolerance from a
//     point already verified). When it stops on a point whose miss is within two standard
//     errors of the replicate mean beyond tolerance — possibly noise — that point is first run
//     on fresh seeds (up to three times `replicates` packings) and judged on the larger mean.
//  5. Reachability: a target is reachable when its value, widened by its tolerance, lies in the
//     range the surrogate spans over the bounds (its minimum and maximum, searched like the
//     answer) joined with the range observed in the data inside the bounds. Targets reachable
//     one by one conflict when the surrogate's best compromise misses one by more than its
//     tolerance plus two standard errors of a replicate mean. Then the search gives up the
//     fewest targets that lets it meet all the others (the least weight first; at equal weight
//     ν, then E, then residual friction before peak friction): they keep 1 % of their weight,
//     so the answer meets the rest and takes them as close as that allows, and the loop
//     converges on the rest. An unreachable target, or a conflict, makes the status Infeasible
//     when the verified answer is not within tolerance on every target; the explanation says
//     which targets were kept and which given up, what each alone would need, and what would
//     reach an unreachable one.
//
// Units: SI, angles in degrees where the name says Deg.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace graincal::optimizer {

/// The particle parameters a calibration searches.
struct ParticleParameters {
    double frictionDeg = 30.0;       ///< φ_μ
    double youngModulusPa = 800e6;   ///< E_p
    double poissonRatio = 0.25;      ///< ν_p
    double rollingResistance = 0.0;  ///< μ_r
};

/// What one virtual test at one confining stress reports that a calibration can target.
struct MacroResponse {
    bool ok = false;
    std::string reason;                ///< why not ok (failed run, failed fit)
    double peakFrictionDeg = 0.0;      ///< mobilised at peak
    double residualFrictionDeg = 0.0;  ///< at the largest strain
    double initialModulusPa = 0.0;     ///< E_initial (soil's E, plane-strain converted)
    double secantModulus50Pa = 0.0;    ///< E50 (soil's E, plane-strain converted)
    double poissonRatio = 0.0;         ///< soil's ν
    double porosity = 0.0;             ///< after the isotropic stage
};

struct MeasurementRequest {
    ParticleParameters parameters;
    double confiningPa = 100e3;
    std::uint64_t seed = 1;  ///< the packing replicate
};

struct Measurement {
    MeasurementRequest request;
    MacroResponse response;
    bool fromCache = false;  ///< answered without a new DEM run
};

/// "Run or fetch these tests." Implementations may run requests in parallel; they return the
/// measurements in request order, failed ones with ok = false and a reason.
///
/// calibrate() sends each step's runs in one call (the initial design, then the replicates of
/// each verification), never more new runs in a call than its budget has left, and never a
/// request it already holds (from known() or an earlier call). A response needs ok, and the
/// fields of the targets asked for: peakFrictionDeg, residualFrictionDeg, initialModulusPa or
/// secantModulus50Pa (by the target's definition), poissonRatio; non-finite values (and moduli
/// ≤ 0) are ignored for that target.
class VirtualLaboratory {
  public:
    virtual ~VirtualLaboratory() = default;
    virtual std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests) = 0;
    /// Measurements already available for this laboratory's sample (any parameters), to start
    /// the surrogate from what earlier calibrations and sweeps paid for.
    virtual std::vector<Measurement> known() = 0;
};

enum class ModulusDefinition { Initial, Secant50 };

struct CalibrationTargets {
    std::optional<double> peakFrictionDeg;
    std::optional<double> residualFrictionDeg;
    std::optional<double> youngModulusPa;
    ModulusDefinition modulusDefinition = ModulusDefinition::Secant50;
    std::optional<double> poissonRatio;
    double referenceConfiningPa = 100e3;
};

/// Acceptable error per target (absolute for angles and ν, relative for E) and its weight in
/// the objective. A weight of 0 makes a target monitored: verified and reported, but neither
/// searched for nor required for convergence (at least one target must weigh more than 0).
struct CalibrationTolerances {
    double frictionDeg = 1.0;
    double modulusRelative = 0.10;
    double poisson = 0.05;
    double frictionWeight = 1.0;
    double modulusWeight = 1.0;
    double poissonWeight = 1.0;
};

/// [lower, upper] of each parameter; lower == upper fixes it.
struct ParameterBounds {
    double frictionDeg[2] = {0.0, 89.0};
    double youngModulusPa[2] = {10e6, 100e9};
    double poissonRatio[2] = {0.25, 0.25};
    double rollingResistance[2] = {0.0, 0.0};
};

struct CalibrationBudget {
    int maxRuns = 60;         ///< new DEM runs (cached answers are free)
    double maxSeconds = 900;  ///< wall time
    int replicates = 3;       ///< packings (seeds) each verification runs on
};

struct CalibrationRequest {
    CalibrationTargets targets;
    CalibrationTolerances tolerances;
    ParameterBounds bounds;
    CalibrationBudget budget;
};

enum class CalibrationStatus { Converged, Infeasible, BudgetExhausted, Cancelled };

/// "converged", "infeasible", "budget_exhausted", "cancelled".
std::string_view toString(CalibrationStatus status);

/// One target's outcome: what the surrogate predicted at the answer, what DEM gave (mean over
/// the replicates) and its scatter (sample standard deviation), and whether it is in tolerance.
/// Values are in SI like every struct here (Pa for E, even though `name` is the service's JSON
/// key "E_MPa"); the service converts.
struct TargetOutcome {
    std::string name;  ///< "friction_deg", "E_MPa", "poisson", "residual_friction_deg"
    double target = 0.0;
    double tolerance = 0.0;  ///< absolute, relative for E
    /// The surrogate's prediction at the answer, made before DEM verified it.
    double predicted = 0.0;
    double verified = 0.0;  ///< NaN when verifiedRuns == 0
    double scatter = 0.0;   ///< 0 when verifiedRuns < 2
    int verifiedRuns = 0;   ///< replicates the verified mean is over
    double error = 0.0;     ///< verified − target (relative for E); NaN when not verified
    bool withinTolerance = false;
    bool reachable = true;  ///< false when no parameters within the bounds can get there
    /// The range the surrogate and the data span over the bounds at the reference stress.
    double reachableMin = 0.0;
    double reachableMax = 0.0;
    /// Reachable alone but given up because it conflicts with the other targets: the answer
    /// meets those and takes this one only as close as they allow.
    bool relaxed = false;
};

struct CalibrationProgress {
    std::string phase;  ///< "initial design", "surrogate search", "verification", "done"
    int runsDone = 0;   ///< new DEM runs so far
    /// Weighted normalised error of the best verified point, sqrt(Σ w_t e_t² / Σ w_t) with
    /// e_t = error / tolerance (≤ 1 when every target is within tolerance); −1 before any.
    double bestError = -1.0;
    int iteration = 0;  ///< verifications so far
};

struct CalibrationResult {
    CalibrationStatus status = CalibrationStatus::BudgetExhausted;
    ParticleParameters parameters;
    std::vector<TargetOutcome> targets;
    int runsUsed = 0;       ///< new DEM runs
    int runsFromCache = 0;  ///< answered by the laboratory's cache
    double wallSeconds = 0.0;
    int iterations = 0;  ///< verifications run
    /// sqrt(Σ w_t e_t² / Σ w_t) of the verified answer (see CalibrationProgress); NaN if none.
    double weightedError = 0.0;
    /// m of E ∝ E_p^(1−m) σ_c^m in the final surrogate (fitted, or the prior 1/3 when the data
    /// had no spread in σ_c/E_p); NaN without a modulus target.
    double stiffnessExponent = 0.0;
    /// Plain words: what was found, what could not be reached and why, what would reach it
    /// (e.g. rolling resistance for friction above what smooth spheres give), the trade-off.
    std::string explanation;
    /// The verifying measurements at the answer (all replicates).
    std::vector<Measurement> verification;
};

/// Runs the calibration. Never throws for a target that cannot be met (that is a result);
/// throws std::invalid_argument for inconsistent requests (no target, bounds reversed,
/// tolerances ≤ 0, ν ≥ 0.5, friction ≥ 90°, E ≤ 0), naming the field by its JSON name
/// ("targets", "targets.friction_deg", "targets.residual_friction_deg", "targets.E_MPa",
/// "targets.poisson", "targets.reference_confining_kPa", "tolerances.friction_deg",
/// "tolerances.E_relative", "tolerances.poisson", "weights", "weights.friction", "weights.E",
/// "weights.poisson", "bounds.friction_deg", "bounds.E_MPa", "bounds.poisson",
/// "bounds.rolling_resistance", "budget.max_runs", "budget.max_seconds", "budget.replicates"),
/// each message beginning "<field>: ".
/// `progress` and `cancelled` are called on the calling thread between steps (not during a
/// measure() call); a cancelled calibration returns its best verified answer so far with status
/// Cancelled.
CalibrationResult calibrate(const CalibrationRequest& request, VirtualLaboratory& laboratory,
                            const std::function<void(const CalibrationProgress&)>& progress = {},
                            const std::function<bool()>& cancelled = {});

/// Checks a request without running anything (the same errors calibrate() throws).
void validateCalibrationRequest(const CalibrationRequest& request);

}  // namespace graincal::optimizer
