#pragma once
// Calibration: find particle parameters (interparticle friction φ_μ, particle modulus E_p,
// particle Poisson's ratio ν_p, rolling resistance μ_r) whose virtual tests reproduce the
// macroscopic properties of a soil (SPEC §4).
//
// The optimizer never runs a simulation itself: it asks a MeasurementSource — "run or fetch
// these tests" — which the service implements with its cache and worker pool. So the same
// algorithm runs against a synthetic micro→macro model in the tests and against DEM in the
// product, and every DEM run it causes is stored and reused.
//
// Method (surrogate-assisted inverse design, verified by DEM, with its uncertainty):
//  1. Data: what the laboratory already knows (known()) — a point it knows on `replicates` seeds
//     at the reference stress counts as verified, and ends the calibration at once if it settles
//     every target (step 6) — plus, when that is too little to fit (fewer than
//     clamp(d + 2, 3, 5) distinct parameter points inside the bounds for d free parameters, or
//     no spread in a free parameter), a small maximin Latin hypercube over the bounds (E_p in log
//     space), one packing seed, at the reference confining stress.
//  2. Model, one per target, of every run (surrogate.hpp, kriging.hpp). Dimensional analysis of
//     Hertzian contacts says every dimensionless response (friction, ν, E/E_p) depends on the
//     particle parameters and on σ_c/E_p only; the trend of each target is linear in
//         1,  s = φ_μ/(φ_μ + h),  L = ln(σ_c/E_p),  ν_p − 0.25,  t = μ_r/(μ_r + 0.1)
//     with a Gaussian prior on its coefficients from the study (SPEC §3): peak friction
//     saturates like its eq. 4.17 (h = 29.07°, gain 47.3°), residual friction like eq. 4.18
//     (h = 4.27°); ln(E/E_p) = … + m L, i.e. E ∝ E_p^(1−m) σ_c^m, with prior m = 1/3 ± 0.15
//     (Hertz); ν falls with φ_μ. On top, a Gaussian process (squared-exponential kernel in
//     φ_μ/30°, log10(σ_c/E_p), ν_p/0.25, μ_r/0.1), the trend's coefficients integrated out.
//     Each run is an observation with its own noise: a heteroscedastic variance pooled from
//     the replicates nearby, a share ρ of which is a random effect of its packing (the seed:
//     the same packing under other parameters is a common random number, so candidates run on
//     the same seeds are compared in pairs). The overall scale is integrated out under a
//     conjugate prior, so the predictive of each target's expected response is a Student t
//     (runs + 4 degrees of freedom). Scale, length, ρ and h maximise the marginal likelihood.
//  3. Search: the weighted normalised error J = Σ w_t ρ(e_t) (e_t = error / tolerance, for E
//     ln(E/E_target)/ln(1 + tol); ρ(e) = e², linear beyond three tolerances so that a target out
//     of reach cannot drag the others far) is minimised over the posterior mean with NLopt,
//     DIRECT-L over the bounds (φ_μ, ln E_p, ν_p, μ_r scaled to [0, 1]) then BOBYQA
//     (Nelder–Mead in 1-D) from the global best and the best points seen so far. A tiny penalty
//     prefers μ_r small and the centre of the bounds for parameters no target pins down. The
//     answer is that point, or a point already run that the model finds as probable to meet
//     every target (so the runs at the answer accumulate).
//  4. Runs, one batch of the laboratory's parallelism at a time, the clock (a batch is started
//     only if the batches so far say it ends within max_seconds) and the run budget checked
//     before each: first `replicates` runs at the answer, then the (parameters, seed) of the
//     largest expected gain in the squared probability that the best answer meets every target
//     (a knowledge gradient, allocation.cpp), per run. When no run gains anything worth a run,
//     the calibration has settled.
//  5. Conflicts: targets reachable one by one conflict when the surrogate's best compromise
//     misses one by more than its tolerance plus two standard errors of a replicate mean. Then
//     the search gives up the fewest targets that lets it meet the others (the least weight
//     first; at equal weight ν, then E, then residual friction before peak friction): they keep
//     1 % of their weight, and the other end of the trade-off is verified by DEM before they are
//     conceded. A target out of reach by more than three tolerances (where ρ turns linear) is
//     given up the same way, so that its pull does not take the reachable ones out of tolerance.
//  6. Verdict and uncertainty, from the same model. Converged when the model's probability that
//     each calibrated target's expected response at the answer lies within its tolerance is
//     ≥ 1 − 0.1/T (Bonferroni over the T targets, so every target at once at ≥ 90 %), and at
//     least `replicates` DEM runs at the answer have a mean within every tolerance. Repeated
//     looks (the verdict is asked after every batch) are not corrected for: a posterior
//     probability stays valid under optional stopping when the model holds, and the DEM check at
//     the answer guards against a model that does not; the tests measure the rate at which a
//     `converged` answer truly meets its targets. The plausible region (CalibrationUncertainty)
//     of parameters no target rules out at 90 % (Bonferroni again), its projection per parameter
//     (the intervals, with their width, whether the bounds cut them, "not identified" where
//     they do), its most probable point, and each target's sensitivity to each parameter.
//     Infeasible only when that region is empty and DEM at the nearest verified candidates
//     misses some target with the model as sure (≥ 1 − 0.1/T) that it is beyond the tolerance
//     (the evidence is in the result); Unsettled when the answer's means may meet every target
//     but the budget cannot settle one (the result says how many runs, or grains, would); the
//     explanation is made from these fields: what was found, what each target alone would
//     need, what would reach an unreachable one.
//
// Hardening Soil's m (targets.m): E50^ref is the E50 target at the reference stress (p_ref), and
// every run there has a twin on the same packing at the second stress σ2; the pair gives the
// packing's m = ln(E50(σ2)/E50(p_ref))/ln(σ2/p_ref) (common random numbers: the packing's own
// stiffness, most of its scatter, cancels), a target with its own model, verdict, interval and
// explanation like the others (the model at the reference stress; the E50 model sees both).
//
// The dilatancy angle ψ (targets.psi_deg) is each run's own reading at the reference stress
// (the stage's dilatancy_angle_deg), a target with its own model like friction: it needs no
// other runs, so a request without ψ runs what it ran before.
// Hardening Soil's E_oed^ref (targets.oedometerModulusPa): every run at the reference stress has
// an oedometer twin on the same packing (the same seed, sample size and particle parameters, in
// the same batch), and the packing's tangent modulus at σ1 = p_ref on primary loading is set on
// the reference run (MacroResponse::oedometerModulusPa), as m is: a target modelled like the
// modulus (ln(E_oed/E_p), relative tolerance), with its own verdict, interval and explanation.
// Oedometer runs count against the run budget like any other.
//
// Units: SI, angles in degrees where the name says Deg.

#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace graincal::calibration {

/// The calibration method's version: an earlier calibration's answer is reused only when it was
/// made by the same method (its verdict and intervals are the method's). 2: one model of every
/// run with a packing effect, runs one batch at a time, the model's verdict checked by DEM.
/// 3: two fidelities (the small sample's runs in the same model, chosen per second of cost).
inline constexpr const char* kCalibrationMethodVersion = "3";

/// The particle parameters a calibration searches.
struct ParticleParameters {
    double frictionDeg = 30.0;       ///< φ_μ
    double youngModulusPa = 800e6;   ///< E_p
    double poissonRatio = 0.25;      ///< ν_p
    double rollingResistance = 0.0;  ///< μ_r
};

inline constexpr double kNotMeasured = std::numeric_limits<double>::quiet_NaN();

/// What one virtual test at one confining stress reports that a calibration can target.
struct MacroResponse {
    bool ok = false;
    std::string reason;                ///< why not ok (failed run, failed fit)
    double peakFrictionDeg = 0.0;      ///< mobilised at the fitted curve's peak
    double residualFrictionDeg = 0.0;  ///< at the largest strain
    double initialModulusPa = 0.0;     ///< E_initial (soil's E, plane-strain converted)
    double secantModulus50Pa = 0.0;    ///< E50 (soil's E, plane-strain converted)
    double poissonRatio = 0.0;         ///< soil's ν, initial slope
    // The other definitions (NaN where the run did not measure them).
    double measuredPeakFrictionDeg = kNotMeasured;  ///< largest smoothed σ1/σ3 of the records
    double unloadReloadModulusPa = kNotMeasured;    ///< E_ur of the unload–reload loop
    double poissonSecant50 = kNotMeasured;          ///< ν from the strains at half the peak
    double poissonUnloadReload = kNotMeasured;      ///< ν_ur of the unload–reload loop
    double dilatancyAngleDeg = kNotMeasured;        ///< ψ at the peak dilatancy rate (0: none)
    double porosity = 0.0;                          ///< after the isotropic stage
    /// m of E50 ∝ σ3^m between the reference stress and the second one, on the same packing:
    /// ln(E50(σ2)/E50(p_ref)) / ln(σ2/p_ref). Not a run's own field: the calibration sets it on
    /// a reference-stress run whose twin at the second stress it holds (NaN otherwise).
    double stressExponent = kNotMeasured;
    /// E_oed^ref: the oedometer's tangent modulus at σ1 = p_ref on primary loading. An
    /// oedometer run's own reading; on a reference-stress shear run, its oedometer twin's (the
    /// calibration sets it there; NaN otherwise).
    double oedometerModulusPa = kNotMeasured;
};

/// The sample a run is made on: the request's (the study size, the high fidelity), or the small
/// one, half its width and height (about a quarter of the grains and of the cost) at the same
/// density (porosity or D_r as the request names it): the low fidelity, a cheaper and noisier
/// view of the same test.
enum class Fidelity { Study, Small };

/// The test a run is: the shear test (biaxial or triaxial, the request's) at a confining stress,
/// or the oedometer on the same packing, read at σ1 = confiningPa (the reference stress).
enum class MeasurementTest { Shear, Oedometer };

struct MeasurementRequest {
    ParticleParameters parameters;
    double confiningPa = 100e3;  ///< σ3 of a shear run; σ1 an oedometer is read at
    std::uint64_t seed = 1;      ///< the packing replicate (a packing is a seed and a fidelity)
    Fidelity fidelity = Fidelity::Study;
    MeasurementTest test = MeasurementTest::Shear;
};

struct Measurement {
    MeasurementRequest request;
    MacroResponse response;
    bool fromCache = false;  ///< answered without a new DEM run
    double seconds = 0.0;    ///< what the run cost (its wall time on one worker); 0: unknown
};

/// "Run or fetch these tests." Implementations may run requests in parallel; they return the
/// measurements in request order, failed ones with ok = false and a reason.
///
/// calibrate() sends each step's runs in one call (the initial design, then batches of at most
/// parallelism() runs), never more new runs in a call than its budget has left, and never a
/// request it already holds (from known() or an earlier call). A response needs ok, and the
/// fields of the targets asked for: peakFrictionDeg, residualFrictionDeg, initialModulusPa or
/// secantModulus50Pa (by the target's definition), poissonRatio; an oedometer request's
/// (MeasurementTest::Oedometer, asked only with an E_oed^ref target) needs ok and
/// oedometerModulusPa; non-finite values (and moduli ≤ 0) are ignored for that target.
class MeasurementSource {
  public:
    virtual ~MeasurementSource() = default;
    virtual std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests) = 0;
    /// Measurements already available for this laboratory's sample (any parameters), to start
    /// the surrogate from what earlier calibrations and sweeps paid for.
    virtual std::vector<Measurement> known() = 0;
    /// How many runs it runs at once (its workers): calibrate() hands out runs in batches of
    /// this many, one per worker, so that none waits on another's block.
    virtual std::size_t parallelism() const { return 1; }
    /// Whether it can run the small sample (Fidelity::Small): a laboratory that cannot (a sample
    /// too small to halve) is asked for the study size only, and its known() holds only those.
    virtual bool offersSmallSample() const { return false; }
    /// A small run's expected cost over a study-sized one's before any was measured: the ratio
    /// of grains × steps (a quarter of the grains, the same steps to the same strain).
    virtual double smallSampleCostRatio() const { return 0.25; }
};

/// The definitions a target names, as a laboratory report does (SPEC §4).
enum class ModulusDefinition { Initial, Secant50, UnloadReload };
enum class FrictionDefinition { FittedPeak, MeasuredPeak, Residual };
enum class PoissonDefinition { Initial, Secant50, UnloadReload };

/// Each definition as a request names it (the calibration request table's choices): "E50",
/// "initial", "E_ur"; "fitted_peak", "measured_peak", "residual"; "initial", "secant50",
/// "unload_reload".
std::string_view toString(ModulusDefinition definition);
std::string_view toString(FrictionDefinition definition);
std::string_view toString(PoissonDefinition definition);
/// Every definition of each kind, in the order the request table lists them.
inline constexpr ModulusDefinition kModulusDefinitions[] = {
    ModulusDefinition::Secant50, ModulusDefinition::Initial, ModulusDefinition::UnloadReload};
inline constexpr FrictionDefinition kFrictionDefinitions[] = {
    FrictionDefinition::MeasuredPeak, FrictionDefinition::FittedPeak, FrictionDefinition::Residual};
inline constexpr PoissonDefinition kPoissonDefinitions[] = {
    PoissonDefinition::Initial, PoissonDefinition::Secant50, PoissonDefinition::UnloadReload};

/// A response's modulus, friction angle and Poisson's ratio under a definition.
double modulusOf(const MacroResponse& response, ModulusDefinition definition);
double frictionOf(const MacroResponse& response, FrictionDefinition definition);
double poissonOf(const MacroResponse& response, PoissonDefinition definition);

struct CalibrationTargets {
    std::optional<double> peakFrictionDeg;
    std::optional<double> residualFrictionDeg;
    std::optional<double> youngModulusPa;
    ModulusDefinition modulusDefinition = ModulusDefinition::Secant50;
    /// What peakFrictionDeg names; Residual makes it the residual friction (then
    /// residualFrictionDeg must be unset).
    FrictionDefinition frictionDefinition = FrictionDefinition::FittedPeak;
    std::optional<double> poissonRatio;
    PoissonDefinition poissonDefinition = PoissonDefinition::Secant50;
    /// ψ, the shear test's dilatancy angle at its peak dilatancy rate (the stage's own reading,
    /// by the flow rule of the test's mode), at referenceConfiningPa; in [0, 45)°.
    std::optional<double> dilatancyDeg;
    double referenceConfiningPa = 100e3;
    /// Hardening Soil's m of E50 = E50^ref (σ3/p_ref)^m (cohesionless: c = 0), p_ref being
    /// referenceConfiningPa and E50^ref youngModulusPa (which it needs, under Secant50). Modelled
    /// per packing as the paired ratio ln(E50(σ2)/E50(p_ref))/ln(σ2/p_ref) of one seed at both
    /// stresses (common random numbers: the packing's own stiffness cancels), so every run at
    /// the reference stress has a twin at secondConfiningPa.
    std::optional<double> stressExponent;
    /// σ2 (differs from referenceConfiningPa by ≥ 10 %); unset: 4 × referenceConfiningPa (the
    /// paired m's scatter falls as 1/ln(σ2/p_ref): half of what 2 p_ref gives, for the same runs).
    std::optional<double> secondConfiningPa;
    /// Hardening Soil's E_oed^ref: the oedometer's tangent modulus at σ1 = referenceConfiningPa
    /// on primary loading, from an oedometer twin of every reference-stress run.
    std::optional<double> oedometerModulusPa;
    /// The oedometer's loading stages (increasing, at least five, bracketing the reference
    /// stress between the geometric means of the first two and of the last two); empty: the
    /// soil report's default stages scaled by referenceConfiningPa / its p_ref
    /// (oedometerStagesPaOf).
    std::vector<double> oedometerStagesPa;
};

/// The second stress of an m target: the request's, or 4 × the reference stress.
inline double secondConfiningPaOf(const CalibrationTargets& targets) {
    return targets.secondConfiningPa.value_or(4.0 * targets.referenceConfiningPa);
}

/// The oedometer stages of an E_oed^ref target: the request's, or the soil report request's
/// default stages (its table's) scaled by referenceConfiningPa over the soil report's default
/// p_ref, so that at p_ref 100 kPa a soil report's oedometer runs are a calibration's.
std::vector<double> oedometerStagesPaOf(const CalibrationTargets& targets);

// The defaults of these request structs are the calibration request table's
// (contract/src/calibration_request_table.cpp), in SI; a test holds them equal.

/// Acceptable error per target (absolute for angles and ν, relative for E) and its weight in
/// the objective. A weight of 0 makes a target monitored: verified and reported, but neither
/// searched for nor required for convergence (at least one target must weigh more than 0).
struct CalibrationTolerances {
    double frictionDeg = 1.0;
    double modulusRelative = 0.10;
    double poisson = 0.05;
    double dilatancyDeg = 2.0;               ///< absolute, for ψ
    double stressExponent = 0.05;            ///< absolute, for m
    double oedometerModulusRelative = 0.10;  ///< relative, for E_oed^ref
    double frictionWeight = 1.0;
    double modulusWeight = 1.0;
    double poissonWeight = 1.0;
    double dilatancyWeight = 1.0;
    double stressExponentWeight = 1.0;
    double oedometerModulusWeight = 1.0;
};

/// [lower, upper] of each parameter; lower == upper fixes it.
struct ParameterBounds {
    double frictionDeg[2] = {0.0, 89.0};
    double youngModulusPa[2] = {10e6, 100e9};
    double poissonRatio[2] = {0.25, 0.25};
    double rollingResistance[2] = {0.0, 0.0};
};

struct CalibrationBudget {
    int maxRuns = 60;         ///< new DEM runs, small ones too (cached answers are free)
    double maxSeconds = 900;  ///< wall time
    int replicates = 3;       ///< DEM runs (packings) at the answer before it may converge
    /// Whether the calibration may spend runs on the small sample (Fidelity::Small) where they
    /// teach more per second than study-sized ones (and the laboratory offers it); off: study
    /// size only. Off by default, as the request table's "off" (budget.low_fidelity): on the
    /// README's DEM example it cost more than the study size alone (README, Benchmarks).
    bool lowFidelity = false;
};

struct CalibrationRequest {
    CalibrationTargets targets;
    CalibrationTolerances tolerances;
    ParameterBounds bounds;
    CalibrationBudget budget;
};

/// Converged: every calibrated target settled within tolerance at the answer. Infeasible: no
/// parameters within the bounds are plausible and DEM at the nearest candidates misses by more
/// than the scatter allows (the evidence is in the result). Unsettled: the answer's means may
/// meet the targets, but the packings scatter too much to settle at least one with the budget
/// (the result says how many replicates, or how many grains, would). BudgetExhausted: stopped
/// before any of these could be said.
/// Unmeasurable: a target's definition gave no value on most runs of this sample (a dense sample
/// that still dilates in its unload-reload loop, a curve without a peak): said after the
/// initial design instead of spending the budget around the holes.
enum class CalibrationStatus {
    Converged,
    Infeasible,
    Unsettled,
    BudgetExhausted,
    Cancelled,
    Unmeasurable
};

/// "converged", "infeasible", "unsettled", "budget_exhausted", "cancelled", "unmeasurable".
std::string_view toString(CalibrationStatus status);

/// Whether the answer meets a target, by the model (see the method, step 6) at the one-sided
/// level 1 − (1 − verdictLevel)/T: Within when the model's probability that the expected
/// response is within tolerance reaches it and ≥ `replicates` runs there have a mean within
/// tolerance; Outside when the model is as sure it is beyond one edge and the runs' mean is
/// outside; Unsettled when neither: the packings scatter too much to tell with these runs.
enum class Settlement { Within, Outside, Unsettled };

/// "within", "outside", "unsettled".
std::string_view toString(Settlement settlement);

/// One target's statistical verdict at a verified point.
struct TargetVerdict {
    Settlement settled = Settlement::Unsettled;
    /// The model's standard error of the expected response at the point (its Student t's
    /// scale; relative for E); NaN when not verified.
    double standardError = 0.0;
    /// The model's estimate of the expected response at the point (its posterior location, in
    /// the target's SI unit; for E the median E_p e^μ of the modelled ln(E/E_p)): what the
    /// standard error is the uncertainty of. NaN when not judged.
    double expected = kNotMeasured;
    /// The Student t's degrees of freedom (the runs plus the scale prior's).
    double degreesOfFreedom = 0.0;
    /// Runs at the point in all that would settle the target if the model's location and the
    /// scatter stayed as they are (0 when settled; −1 when no number would: the location sits
    /// on the tolerance's edge).
    int replicatesToSettle = 0;
    /// Or: the factor on the number of grains per sample that would settle it with the
    /// replicates run, the packings' scatter falling as 1/√(grains) (NaN when none would).
    double grainsFactorToSettle = 1.0;
};

/// For a target out of reach within the bounds: the bound whose change would take it toward its
/// target (the explanation's "what would reach it", as data).
struct BoundsRemedy {
    /// "bounds.friction_deg", "bounds.E_MPa", "bounds.poisson" or "bounds.rolling_resistance".
    std::string field;
    /// Which end of it to move; Either: widen it (the direction is not known).
    enum class End { Lower, Upper, Either };
    End end = End::Upper;
    /// The end's value that would reach the target, SI (Pa for E_p); NaN when not estimated.
    double value = 0.0;
    /// The target's value the surrogate predicts there; NaN when not estimated.
    double predicted = 0.0;
};

/// "lower", "upper", "either".
std::string_view toString(BoundsRemedy::End end);

/// One target's outcome: what the surrogate predicted at the answer, what DEM gave (mean over
/// the replicates) and its scatter (sample standard deviation), and whether it is in tolerance.
/// Values are in SI like every struct here (Pa for E, even though `name` is the service's JSON
/// key "E_MPa"); the service converts.
struct TargetOutcome {
    std::string name;  ///< "friction_deg", "E_MPa", "poisson", "residual_friction_deg", "m",
                       ///< "E_oed_MPa"
    double target = 0.0;
    double tolerance = 0.0;  ///< absolute, relative for E
    /// The surrogate's prediction at the answer, made before DEM verified it.
    double predicted = 0.0;
    double verified = 0.0;         ///< NaN when verifiedRuns == 0
    double scatter = 0.0;          ///< 0 when verifiedRuns < 2
    int verifiedRuns = 0;          ///< replicates the verified mean is over
    double error = 0.0;            ///< verified − target (relative for E); NaN when not verified
    bool withinTolerance = false;  ///< the verified mean is (a point estimate; see verdict)
    TargetVerdict verdict;
    bool reachable = true;  ///< false when no parameters within the bounds can get there
    /// The range the surrogate and the data span over the bounds at the reference stress.
    double reachableMin = 0.0;
    double reachableMax = 0.0;
    /// Reachable alone but given up because it conflicts with the other targets: the answer
    /// meets those and takes this one only as close as they allow.
    bool relaxed = false;
    /// Weight > 0; false: monitored (verified and reported, not searched for nor required).
    bool calibrated = true;
    /// When out of reach: what would reach it (none when no bound would, e.g. friction below
    /// what frictionless spheres give).
    std::optional<BoundsRemedy> remedy;
    /// When the targets conflict (reachable one by one, not together): the parameters this
    /// target alone would need, on the final surrogate.
    std::optional<ParticleParameters> alone;
};

/// The particle parameters a calibration names, in order, with their JSON names.
enum class Parameter { Friction, Modulus, Poisson, Rolling };
/// "friction_deg", "E_MPa", "poisson", "rolling_resistance".
std::string_view toString(Parameter parameter);

/// One parameter's interval: the projection of the plausible region (see
/// CalibrationUncertainty) on it.
struct ParameterInterval {
    Parameter parameter = Parameter::Friction;
    bool free = false;   ///< false: fixed by equal bounds; lower = upper = the value
    double lower = 0.0;  ///< SI (Pa for E_p); NaN when the region is empty
    double upper = 0.0;
    /// The region reaches this end of the search bounds: the interval may go on beyond it.
    bool atLowerBound = false;
    bool atUpperBound = false;
    /// The calibrated target that moves most per step of this parameter at the answer (the
    /// one that pins it); empty for a fixed parameter.
    std::string pinnedBy;
    /// upper − lower (SI), and upper / lower (E_p's interval reads as a factor); NaN when the
    /// region is empty.
    double width = 0.0;
    double ratio = 0.0;
    /// This parameter's value at the region's most probable point (CalibrationUncertainty::best).
    double mostProbable = 0.0;
    /// false: the interval runs to a search bound, so these targets do not bound the parameter
    /// on that side (a flat response: peak friction hardly rises above φ_μ ≈ 35°); the
    /// explanation says "not identified by these targets".
    bool identified = true;
    /// When not identified: targets, in words, that respond to this parameter where these do not
    /// and would pin it ("residual friction", "dilatancy", "E50 at a second confining stress").
    std::vector<std::string> wouldPin;
};

/// How a target responds to a parameter at the answer, on the surrogate.
struct Sensitivity {
    std::string target;  ///< the target's name
    Parameter parameter = Parameter::Friction;
    /// d(target)/d(parameter) in SI per SI: deg/deg, Pa/Pa, Pa/deg, deg/Pa, ...
    double derivative = 0.0;
    /// Tolerances the target moves per step of the parameter (1° of φ_μ, 10 % of E_p, 0.01 of
    /// ν_p, 0.01 of μ_r; relative for E): |value| ≥ 1 pins the parameter to within a step.
    double tolerancesPerStep = 0.0;
};

/// The answer's uncertainty, from the surrogate's posterior (mean m and variance v of each
/// target's expected response, the DEM verifications included). A parameter set is plausible at
/// `level` when no target rules it out: for every target, |m − target| ≤ tolerance + z √v with
/// z = Φ⁻¹(1 − (1 − level)/T) over the T targets (Bonferroni). So a parameter set whose expected
/// responses meet every target within tolerance is left out with probability at most
/// 1 − level; as the data grow, v → 0 and the region shrinks to exactly those parameters.
struct CalibrationUncertainty {
    double level = 0.9;
    std::vector<std::string> targets;  ///< those the region is for (relaxed ones left out)
    bool regionEmpty = true;
    std::vector<ParameterInterval> intervals;  ///< φ_μ, E_p, ν_p, μ_r
    /// The most probable point of the region: the largest Π_t P(|expected − target| ≤ tol).
    ParticleParameters best;
    double bestProbability = 0.0;
    bool answerInside = false;               ///< the verified answer lies in the region
    std::vector<Sensitivity> sensitivities;  ///< per calibrated target and free parameter
};

/// The DEM evidence behind a verdict of infeasibility: a verified candidate and, per target,
/// its mean's verdict.
struct CandidateEvidence {
    ParticleParameters parameters;
    std::vector<double> mean;  ///< per target, in result order
    std::vector<TargetVerdict> verdicts;
    int replicates = 0;
};

/// Targets reachable one by one but not together: the parameter whose values they alone would
/// need lie furthest apart, and the targets that pin it (each cannot be met at the others'
/// value of it). No parameter when none separates them: they conflict through all of them.
struct ConflictAccount {
    std::optional<Parameter> parameter;
    std::vector<std::string> targets;
};

/// Why the calibration loop ended.
enum class StopReason {
    Converged,              ///< every target kept (not given up) settled within tolerance
    RunBudget,              ///< budget.maxRuns spent
    TimeBudget,             ///< budget.maxSeconds spent
    Settled,                ///< no run would gain anything worth a run (see the method, step 4)
    IterationLimit,         ///< the laboratory answered every run from its cache, many times over
    Cancelled,              ///< the caller cancelled
    LaboratoryFailed,       ///< the laboratory could not run the answer
    DefinitionNotMeasured,  ///< a target's definition gave no value on most runs (Unmeasurable)
};

/// "converged", "run_budget", "time_budget", "settled", "iteration_limit", "cancelled",
/// "laboratory_failed", "definition_not_measured".
std::string_view toString(StopReason reason);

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
    int oedometerRuns = 0;  ///< of runsUsed, the oedometer twins (an E_oed^ref target's)
    /// New DEM runs and their seconds (as the laboratory measured them) per fidelity
    /// (Fidelity::Study, Fidelity::Small); and the small runs of the store the model used.
    struct FidelitySpend {
        int runs = 0;
        double seconds = 0.0;
        int known = 0;  ///< runs the laboratory already held (known()) that fed the model
    };
    FidelitySpend study;
    FidelitySpend small;
    /// The cost in study-sized run-equivalents: study runs plus small runs × their cost ratio
    /// (measured, or the laboratory's prior ratio before any was).
    double studyRunEquivalents = 0.0;
    double wallSeconds = 0.0;
    int iterations = 0;  ///< verifications run
    /// sqrt(Σ w_t e_t² / Σ w_t) of the verified answer (see CalibrationProgress); NaN if none.
    double weightedError = 0.0;
    /// m of E ∝ E_p^(1−m) σ_c^m in the final surrogate (fitted, or the prior 1/3 when the data
    /// had no spread in σ_c/E_p); NaN without a modulus target.
    double stiffnessExponent = 0.0;
    /// The verdict's level: every target at once (each at 1 − (1 − level)/T, see Settlement).
    double verdictLevel = 0.9;
    /// Intervals, the best point and the sensitivities.
    CalibrationUncertainty uncertainty;
    /// For Infeasible: the nearest verified candidates and their verdicts per target.
    std::vector<CandidateEvidence> evidence;
    /// Why the loop ended (the status says what that means for the answer).
    StopReason stop = StopReason::Converged;
    /// For Infeasible with every target reachable alone: how they conflict.
    std::optional<ConflictAccount> conflict;
    /// Plain words made from the fields above: what was found, what could not be reached and
    /// why, what would reach it (e.g. rolling resistance for friction above what smooth spheres
    /// give), the trade-off, the intervals and what would settle an unsettled target.
    std::string explanation;
    /// The verifying measurements at the answer (all replicates).
    std::vector<Measurement> verification;
};

/// Runs the calibration. Never throws for a target that cannot be met (that is a result);
/// throws std::invalid_argument for inconsistent requests (no target, bounds reversed,
/// tolerances ≤ 0, ν ≥ 0.5, friction ≥ 90°, E ≤ 0), naming the field by its JSON name
/// ("targets", "targets.friction_deg", "targets.residual_friction_deg", "targets.E_MPa",
/// "targets.poisson", "targets.psi_deg", "targets.reference_confining_kPa", "targets.m",
/// "targets.second_confining_kPa", "targets.E_oed_MPa", "targets.oedometer_stages_kPa",
/// "tolerances.friction_deg", "tolerances.E_relative", "tolerances.poisson", "tolerances.psi_deg",
/// "tolerances.m", "tolerances.E_oed_relative", "weights", "weights.friction", "weights.E",
/// "weights.poisson", "weights.psi", "weights.m", "weights.E_oed", "bounds.friction_deg",
/// "bounds.E_MPa", "bounds.poisson", "bounds.rolling_resistance", "budget.max_runs",
/// "budget.max_seconds", "budget.replicates"), each message beginning "<field>: ".
/// `progress` and `cancelled` are called on the calling thread between steps (not during a
/// measure() call); a cancelled calibration returns its best verified answer so far with status
/// Cancelled.
CalibrationResult calibrate(const CalibrationRequest& request, MeasurementSource& laboratory,
                            const std::function<void(const CalibrationProgress&)>& progress = {},
                            const std::function<bool()>& cancelled = {});

/// Checks a request without running anything (the same errors calibrate() throws).
void validateCalibrationRequest(const CalibrationRequest& request);

}  // namespace graincal::calibration
