#pragma once
// Closed-form micro→macro models standing in for DEM in the calibration and correlation tests,
// and the laboratory that answers with them (a cache: a repeated request is answered fromCache;
// it counts new runs and calls).
//
// SyntheticModel has the study's functional forms (SPEC §3) with other constants, so that a
// calibration against it does not recover the surrogate's prior means (calibration_surrogate.cpp:
// the study's eq. 4.17 and 4.18, m = 1/3, ν falling with φ_μ/(φ_μ + 29°)):
//     φ_peak = a + b φ_μ/(c + φ_μ) + G (1 − exp(−μ_r/0.08))   (a = 9, b = 40, c = 18; the study's
//              eq. 4.17 has 4.97, 47.3, 29.07)
//     φ_res  = 7 + 11 φ_μ/(8 + φ_μ) + 0.6 G (1 − exp(−μ_r/0.08))   (eq. 4.18: 5, 12.6, 4.27)
//     E50    = C E_p^(1−m) σ_c^m (0.2 + 0.8 φ_μ/(15 + φ_μ)),  m = 0.4 (Hertz: 1/3),  E_i = 1.8 E50
//     ν      = 0.44 − 0.2 φ_μ/(25 + φ_μ) + 0.1 (ν_p − 0.25)
// with optional noise that depends on the seed (the packing) and the parameters.
// SyntheticModel::study() is the study's own laws, for the correlation tests that fit them.
//
// CoupledModel is not the surrogate's prior in any term, so that a calibration against it tests
// the method, not its priors: other functional forms (tanh, power, exponential saturation),
// coupled terms (friction falls with softer grains; ν rises with E_p), m = 0.42, and noise of a
// known size that grows with φ_μ (heteroscedastic), as DEM's does.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "graincal/calibration/calibration.hpp"

namespace graincal::calibration::testing {

/// Deterministic noise: a normal draw per (request, stream), the same for the same request.
struct PackingNoise {
    static std::uint64_t mix(std::uint64_t h, double v) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &v, sizeof bits);
        h ^= bits + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
        return h;
    }
    static std::uint64_t hash(const MeasurementRequest& r, std::uint64_t stream = 0) {
        std::uint64_t h = r.seed * 0x9e3779b97f4a7c15ULL + stream * 0xd1b54a32d192ed03ULL;
        h = mix(h, r.parameters.frictionDeg);
        h = mix(h, r.parameters.youngModulusPa);
        h = mix(h, r.parameters.poissonRatio);
        h = mix(h, r.parameters.rollingResistance);
        return mix(h, r.confiningPa);
    }
    static std::uint64_t next(std::uint64_t& s) {
        std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
        z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
        z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
        return z ^ (z >> 31);
    }
    static double normal(std::uint64_t& s) {  // Box–Muller
        const double u1 = (static_cast<double>(next(s) >> 11) + 0.5) * 0x1.0p-53;
        const double u2 = static_cast<double>(next(s) >> 11) * 0x1.0p-53;
        return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
    }
};

/// One run's standard normal draws, each split into the packing's own effect (a share
/// `packingShare` of the variance, a function of the seed and the stream alone: the same under
/// any parameters and at every stress) and the run's own.
class PackingDraws {
  public:
    PackingDraws(const MeasurementRequest& r, std::uint64_t stream, std::uint64_t packingStream,
                 double packingShare)
        : shared_(PackingNoise::hash(packingOnly(r.seed), packingStream)),
          own_(PackingNoise::hash(r, stream)),
          a_(std::sqrt(packingShare)),
          b_(std::sqrt(1.0 - packingShare)) {}
    double operator()() {
        return a_ * PackingNoise::normal(shared_) + b_ * PackingNoise::normal(own_);
    }

  private:
    static MeasurementRequest packingOnly(std::uint64_t seed) {
        MeasurementRequest packing;
        packing.seed = seed;
        packing.confiningPa = 0.0;
        packing.parameters = {0.0, 0.0, 0.0, 0.0};
        return packing;
    }
    std::uint64_t shared_;
    std::uint64_t own_;
    double a_;
    double b_;
};

struct SyntheticModel {
    double frictionBaseDeg = 9.0;
    double frictionGainDeg = 40.0;
    double frictionSaturationDeg = 18.0;
    double rollingGainDeg = 14.0;
    double residualBaseDeg = 7.0;
    double residualGainDeg = 11.0;
    double residualSaturationDeg = 8.0;
    double stiffnessExponent = 0.4;
    double modulusConstant = 0.68;
    double poissonBase = 0.44;
    double poissonDrop = 0.2;
    double poissonSaturationDeg = 25.0;
    double frictionNoiseDeg = 0.0;
    double modulusNoise = 0.0;  ///< relative (log-normal)
    double poissonNoise = 0.0;

    /// The study's laws (eq. 4.17 and 4.18, m = 1/3): the surrogate's prior means.
    static SyntheticModel study() {
        SyntheticModel m;
        m.frictionBaseDeg = 4.97;
        m.frictionGainDeg = 17.49 / 0.37;
        m.frictionSaturationDeg = 10.756 / 0.37;
        m.residualBaseDeg = 5.00;
        m.residualGainDeg = 270.404 / 21.41;
        m.residualSaturationDeg = 91.5 / 21.41;
        m.stiffnessExponent = 1.0 / 3.0;
        m.poissonBase = 0.42;
        m.poissonDrop = 0.18;
        m.poissonSaturationDeg = 20.0;
        return m;
    }

    double peakFriction(const ParticleParameters& p) const {
        return frictionBaseDeg +
               frictionGainDeg * p.frictionDeg / (frictionSaturationDeg + p.frictionDeg) +
               rolling(p);
    }
    double residualFriction(const ParticleParameters& p) const {
        return residualBaseDeg +
               residualGainDeg * p.frictionDeg / (residualSaturationDeg + p.frictionDeg) +
               0.6 * rolling(p);
    }
    double secantModulus(const ParticleParameters& p, double confiningPa) const {
        const double m = stiffnessExponent;
        return modulusConstant * std::pow(p.youngModulusPa, 1.0 - m) * std::pow(confiningPa, m) *
               (0.2 + 0.8 * p.frictionDeg / (15.0 + p.frictionDeg));
    }
    double poisson(const ParticleParameters& p) const {
        return poissonBase - poissonDrop * p.frictionDeg / (poissonSaturationDeg + p.frictionDeg) +
               0.1 * (p.poissonRatio - 0.25);
    }

    MacroResponse respond(const MeasurementRequest& r) const {
        const ParticleParameters& p = r.parameters;
        std::uint64_t state = PackingNoise::hash(r);
        MacroResponse out;
        out.ok = true;
        out.peakFrictionDeg = peakFriction(p) + frictionNoiseDeg * PackingNoise::normal(state);
        out.residualFrictionDeg =
            residualFriction(p) + frictionNoiseDeg * PackingNoise::normal(state);
        const double e50 =
            secantModulus(p, r.confiningPa) * std::exp(modulusNoise * PackingNoise::normal(state));
        out.secantModulus50Pa = e50;
        out.initialModulusPa = 1.8 * e50;
        out.poissonRatio = poisson(p) + poissonNoise * PackingNoise::normal(state);
        out.porosity = 0.16;
        return out;
    }

  private:
    double rolling(const ParticleParameters& p) const {
        return rollingGainDeg * (1.0 - std::exp(-p.rollingResistance / 0.08));
    }
};

struct CoupledModel {
    /// Scale the noise terms (0: exact); `noiseStream` makes other packings of the same seeds,
    /// for repeating a calibration on independent noise.
    double frictionNoise = 1.0;
    double modulusNoise = 1.0;
    double poissonNoise = 1.0;
    std::uint64_t noiseStream = 0;

    double peakFriction(const ParticleParameters& p) const {
        return 17.0 + 23.0 * std::tanh(p.frictionDeg / 24.0) +
               1.2 * std::log10(p.youngModulusPa / 1e9) * p.frictionDeg / 60.0 +
               10.0 * std::sqrt(p.rollingResistance);
    }
    double residualFriction(const ParticleParameters& p) const {
        return 14.0 + 12.0 * (1.0 - std::exp(-p.frictionDeg / 9.0)) +
               6.0 * std::sqrt(p.rollingResistance);
    }
    double secantModulus(const ParticleParameters& p, double confiningPa) const {
        constexpr double m = 0.42;
        return 0.9 * std::pow(p.youngModulusPa, 1.0 - m) * std::pow(confiningPa, m) *
               std::pow(1.0 - 0.85 * std::exp(-p.frictionDeg / 12.0), 1.3);
    }
    double poisson(const ParticleParameters& p) const {
        return 0.38 - 0.14 * (1.0 - std::exp(-p.frictionDeg / 30.0)) +
               0.015 * std::log10(p.youngModulusPa / 1e9) + 0.05 * (p.poissonRatio - 0.25);
    }
    /// Standard deviations between packings: they grow with φ_μ, as DEM's do.
    double frictionScatterDeg(const ParticleParameters& p) const {
        return frictionNoise * (0.35 + 0.012 * p.frictionDeg);
    }
    double modulusScatter(const ParticleParameters& p) const {  ///< relative (log-normal)
        return modulusNoise * (0.04 + 0.0008 * p.frictionDeg);
    }
    double poissonScatter(const ParticleParameters& p) const {
        return poissonNoise * (0.012 + 0.0002 * p.frictionDeg);
    }

    MacroResponse respond(const MeasurementRequest& r) const {
        const ParticleParameters& p = r.parameters;
        std::uint64_t state = PackingNoise::hash(r, noiseStream);
        MacroResponse out;
        out.ok = true;
        out.peakFrictionDeg = peakFriction(p) + frictionScatterDeg(p) * PackingNoise::normal(state);
        out.residualFrictionDeg =
            residualFriction(p) + frictionScatterDeg(p) * PackingNoise::normal(state);
        const double e50 = secantModulus(p, r.confiningPa) *
                           std::exp(modulusScatter(p) * PackingNoise::normal(state));
        out.secantModulus50Pa = e50;
        out.initialModulusPa = 1.6 * e50;
        out.poissonRatio = poisson(p) + poissonScatter(p) * PackingNoise::normal(state);
        out.porosity = 0.17;
        return out;
    }
};

/// A laboratory as hard as DEM (issue 19), outside the surrogate's family in every term:
///  - peak friction 16° + 17° tanh(φ_μ/13°) + 0.8° log10(E_p/1 GPa): it hardly rises above
///    φ_μ ≈ 35° (0.8° from 35° to 60°), as DEM's does on small samples;
///  - E50 = 1.1 E_p^0.55 σ_c^0.45 (1 − 0.8 exp(−φ_μ/9°))^1.5 (m = 0.45, not Hertz's 1/3);
///  - ν_ur = 0.16 + 0.08 exp(−φ_μ/20°) + 0.02 log10(E_p/1 GPa);
///  - scatter between packings at DEM's size: on a small sample (25 × 50 mm) SD 2.2° of peak
///    friction, 18 % of E50, 0.05 of ν_ur; at the study's size 0.5°, 9 %, 0.05;
///  - a share `packingShare` of that variance is the packing's (the seed's) own effect,
///    the same under any parameters (seed 3 of a DEM study was always lowest).
struct HardModel {
    bool smallSample = true;
    double packingShare = 0.5;
    std::uint64_t noiseStream = 0;

    double peakFriction(const ParticleParameters& p) const {
        return 16.0 + 17.0 * std::tanh(p.frictionDeg / 13.0) +
               0.8 * std::log10(p.youngModulusPa / 1e9);
    }
    double secantModulus(const ParticleParameters& p, double confiningPa) const {
        return 1.1 * std::pow(p.youngModulusPa, 0.55) * std::pow(confiningPa, 0.45) *
               std::pow(1.0 - 0.8 * std::exp(-p.frictionDeg / 9.0), 1.5);
    }
    double poissonUnloadReload(const ParticleParameters& p) const {
        return 0.16 + 0.08 * std::exp(-p.frictionDeg / 20.0) +
               0.02 * std::log10(p.youngModulusPa / 1e9);
    }
    double frictionScatterDeg() const { return smallSample ? 2.2 : 0.5; }
    double modulusScatter() const { return smallSample ? 0.18 : 0.09; }  ///< relative (log)
    double poissonScatter() const { return 0.05; }

    MacroResponse respond(const MeasurementRequest& r) const {
        const ParticleParameters& p = r.parameters;
        PackingDraws draw(r, noiseStream, noiseStream + 7777, packingShare);
        MacroResponse out;
        out.ok = true;
        out.peakFrictionDeg = peakFriction(p) + frictionScatterDeg() * draw();
        out.residualFrictionDeg = out.peakFrictionDeg - 4.0;
        const double e50 = secantModulus(p, r.confiningPa) * std::exp(modulusScatter() * draw());
        out.secantModulus50Pa = e50;
        out.initialModulusPa = 1.7 * e50;
        out.poissonUnloadReload = poissonUnloadReload(p) + poissonScatter() * draw();
        out.poissonRatio = out.poissonUnloadReload + 0.1;
        out.porosity = 0.18;
        return out;
    }
};

/// A laboratory for calibrations by E50^ref and m, harder than DEM's:
///  - E50 = 1.1 E_p^(1−m) σ_c^m (1 − 0.8 exp(−φ_μ/9°))^1.5 with a stress exponent that varies
///    with the particles, outside the model's trend family (which is linear in ln(σ_c/E_p)):
///        m(φ_μ, E_p) = 0.45 − 0.16 exp(−φ_μ/14°) − 0.04 (1 + tanh(log10(E_p/3 GPa)))
///    so m < 0.45 everywhere (0.22–0.45 over φ_μ 0–70°, E_p 0.1–100 GPa), where real sands
///    reach 0.5–0.6;
///  - peak friction 16° + 17° tanh(φ_μ/13°) + 0.8° log10(E_p/1 GPa) (HardModel's, flat above
///    φ_μ ≈ 35°);
///  - scatter between study-sized packings: 9 % of E50 and 0.5° of friction, of which a share
///    `packingShare` of the variance is the packing's (the seed's) own effect, the same under
///    any parameters and at every stress (a packing is built once and compressed to each
///    stress), the rest the run's own;
///  - the dilatancy angle ψ at the peak dilatancy rate by a law outside the trend family (an
///    exponential-power rise in φ_μ, slower than the peak's, times a tanh in E_p):
///        ψ(φ_μ, E_p) = 22° (1 − exp(−(φ_μ/20°)^1.2)) (1 + 0.1 tanh(log10(E_p/1 GPa)))
///    so ψ < 24° everywhere (17.5° at φ_μ 30°, E_p 800 MPa: DEM's dense study-sized sample
///    measured 15.5 ± 0.5°), scattering between packings by 0.9° (SD) at the study's size (the
///    soil report's SE of 0.54° over 3 packings) and 1.8° on the small sample (a quarter of the
///    grains), a share kDilatancyWithFriction of it the run's friction draw (a packing that
///    peaks high dilates more), the rest of its own; read as 0 where it would contract, as a
///    stage does. ψ's draw comes after the others: the friction and E50 draws are unchanged.
///  - E_oed^ref of the oedometer twin (MeasurementTest::Oedometer, read at σ1 = its confiningPa)
///    a ratio of E50 there that the model's trend family does not have (tanh in φ_μ, a power of
///    E_p, its own stress exponent):
///        E_oed = E50 (1.35 − 0.5 tanh(φ_μ/25°)) (E_p/1 GPa)^0.03 (σ1/100 kPa)^0.05
///    (0.93 at φ_μ 30°, E_p 1 GPa, as the DEM's dense sand gave 0.89; 1.35 for frictionless
///    grains, 0.86 at 60°), scattering 5 % between study-sized packings (the DEM's 4.3 %) and
///    10 % on the small sample, with half its variance the packing's E50 effect (the same
///    packing is stiff in both tests), the rest the oedometer run's own.
struct HardeningSoilModel {
    /// The correlation of ψ's scatter with peak friction's, run by run.
    static constexpr double kDilatancyWithFriction = 0.6;
    double packingShare = 0.85;
    std::uint64_t noiseStream = 0;

    double stressExponent(const ParticleParameters& p) const {
        return 0.45 - 0.16 * std::exp(-p.frictionDeg / 14.0) -
               0.04 * (1.0 + std::tanh(std::log10(p.youngModulusPa / 3e9)));
    }
    double peakFriction(const ParticleParameters& p) const {
        return 16.0 + 17.0 * std::tanh(p.frictionDeg / 13.0) +
               0.8 * std::log10(p.youngModulusPa / 1e9);
    }
    double dilatancy(const ParticleParameters& p) const {
        return 22.0 * (1.0 - std::exp(-std::pow(std::max(p.frictionDeg, 0.0) / 20.0, 1.2))) *
               (1.0 + 0.1 * std::tanh(std::log10(p.youngModulusPa / 1e9)));
    }
    static double dilatancyScatterDeg(Fidelity fidelity) {
        return fidelity == Fidelity::Small ? 1.8 : 0.9;
    }
    double secantModulus(const ParticleParameters& p, double confiningPa) const {
        const double m = stressExponent(p);
        return 1.1 * std::pow(p.youngModulusPa, 1.0 - m) * std::pow(confiningPa, m) *
               std::pow(1.0 - 0.8 * std::exp(-p.frictionDeg / 9.0), 1.5);
    }

    double oedometerModulus(const ParticleParameters& p, double stressPa) const {
        return secantModulus(p, stressPa) * (1.35 - 0.5 * std::tanh(p.frictionDeg / 25.0)) *
               std::pow(p.youngModulusPa / 1e9, 0.03) * std::pow(stressPa / 100e3, 0.05);
    }
    double oedometerScatter(Fidelity fidelity) const {
        return fidelity == Fidelity::Small ? 0.10 : 0.05;
    }

    MacroResponse respond(const MeasurementRequest& r) const {
        const ParticleParameters& p = r.parameters;
        if (r.test == MeasurementTest::Oedometer) {
            // The packing's draws in the shear run's order (friction's, then E50's): the second
            // is its E50 effect, half of the oedometer's variance; its own stream is the rest.
            PackingDraws draw(r, noiseStream + 9191, noiseStream + 4242, 0.5);
            draw();
            MacroResponse out;
            out.ok = true;
            out.oedometerModulusPa = oedometerModulus(p, r.confiningPa) *
                                     std::exp(oedometerScatter(r.fidelity) * draw());
            return out;
        }
        PackingDraws draw(r, noiseStream, noiseStream + 4242, packingShare);
        MacroResponse out;
        out.ok = true;
        const double frictionDraw = draw();
        out.peakFrictionDeg = peakFriction(p) + 0.5 * frictionDraw;
        out.residualFrictionDeg = out.peakFrictionDeg - 4.0;
        const double e50 = secantModulus(p, r.confiningPa) * std::exp(0.09 * draw());
        out.secantModulus50Pa = e50;
        out.initialModulusPa = 1.7 * e50;
        out.poissonRatio = 0.3;
        out.porosity = 0.18;
        constexpr double c = kDilatancyWithFriction;
        const double dilatancyDraw = c * frictionDraw + std::sqrt(1.0 - c * c) * draw();
        out.dilatancyAngleDeg =
            std::max(0.0, dilatancy(p) + dilatancyScatterDeg(r.fidelity) * dilatancyDraw);
        return out;
    }
};

template <typename Model>
class ModelMeasurements : public MeasurementSource {
  public:
    explicit ModelMeasurements(Model model = {}, std::vector<Measurement> known = {})
        : model_(model), known_(std::move(known)) {}

    std::vector<Measurement> measure(const std::vector<MeasurementRequest>& requests) override {
        ++calls_;
        largestBatch_ = std::max(largestBatch_, requests.size());
        std::vector<Measurement> out;
        for (const MeasurementRequest& r : requests) {
            Measurement m;
            m.request = r;
            m.fromCache = isCached(r);
            m.response = model_.respond(r);
            if (!m.fromCache) {
                ++newRuns_;
                measured_.push_back(m);
            }
            out.push_back(m);
        }
        return out;
    }

    std::vector<Measurement> known() override { return known_; }

    int newRuns() const { return newRuns_; }
    int calls() const { return calls_; }
    std::size_t largestBatch() const { return largestBatch_; }
    /// Everything run so far (to hand to another laboratory as its known()).
    std::vector<Measurement> everything() const {
        std::vector<Measurement> all = known_;
        all.insert(all.end(), measured_.begin(), measured_.end());
        return all;
    }
    const Model& model() const { return model_; }

  private:
    bool isCached(const MeasurementRequest& r) const {
        for (const Measurement& m : measured_) {
            const ParticleParameters& p = m.request.parameters;
            if (m.request.seed == r.seed && m.request.test == r.test &&
                m.request.confiningPa == r.confiningPa &&
                p.frictionDeg == r.parameters.frictionDeg &&
                p.youngModulusPa == r.parameters.youngModulusPa &&
                p.poissonRatio == r.parameters.poissonRatio &&
                p.rollingResistance == r.parameters.rollingResistance)
                return true;
        }
        return false;
    }

    Model model_;
    std::vector<Measurement> known_;
    std::vector<Measurement> measured_;
    int newRuns_ = 0;
    int calls_ = 0;
    std::size_t largestBatch_ = 0;
};

/// φ_μ in [0, 70]° and E_p in [100 MPa, 100 GPa]: the bounds the studies over many drawn truths
/// search, wide enough for every truth they draw.
/// The confining stress the drawn calibrations target.
inline constexpr double kStudyReferencePa = 100e3;

inline void searchTheStudyBounds(CalibrationRequest& request) {
    request.bounds.frictionDeg[0] = 0.0;
    request.bounds.frictionDeg[1] = 70.0;
    request.bounds.youngModulusPa[0] = 100e6;
    request.bounds.youngModulusPa[1] = 100e9;
}

/// A drawn calibration of a synthetic laboratory's truth: targets at the study size's noise-free
/// laws of `model` (peakFriction, secantModulus, poissonUnloadReload), each moved anywhere inside
/// its tolerance (the truth meets them there, not only at their centre), ν_ur targeted on every
/// third case, the study bounds, 40 runs and 3 replicates.
template <class Model>
CalibrationRequest drawnRequest(const Model& model, const ParticleParameters& truth, int k,
                                double frictionToleranceDeg, std::mt19937_64& random) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    CalibrationRequest r;
    r.tolerances.frictionDeg = frictionToleranceDeg;
    r.tolerances.modulusRelative = 0.15;
    r.tolerances.poisson = 0.03;
    const auto offset = [&] { return unit(random) - 0.5; };
    r.targets.peakFrictionDeg = model.peakFriction(truth) + offset() * r.tolerances.frictionDeg;
    r.targets.youngModulusPa = model.secantModulus(truth, kStudyReferencePa) *
                               (1.0 + offset() * r.tolerances.modulusRelative);
    if (k % 3 == 0) {
        r.targets.poissonRatio = model.poissonUnloadReload(truth) + offset() * r.tolerances.poisson;
        r.targets.poissonDefinition = PoissonDefinition::UnloadReload;
    }
    r.targets.referenceConfiningPa = kStudyReferencePa;
    searchTheStudyBounds(r);
    r.budget.maxRuns = 40;
    r.budget.replicates = 3;
    return r;
}

/// Whether `model`'s noise-free laws at `p` meet every target of `r`.
template <class Model>
bool trulyWithin(const Model& model, const CalibrationRequest& r, const ParticleParameters& p) {
    bool ok =
        std::abs(model.peakFriction(p) - *r.targets.peakFrictionDeg) <= r.tolerances.frictionDeg;
    ok = ok && std::abs(model.secantModulus(p, kStudyReferencePa) / *r.targets.youngModulusPa -
                        1.0) <= r.tolerances.modulusRelative;
    if (r.targets.poissonRatio)
        ok = ok && std::abs(model.poissonUnloadReload(p) - *r.targets.poissonRatio) <=
                       r.tolerances.poisson;
    return ok;
}

/// `visit(p)` at every point of a grid over the request's bounds: φ_μ from 0 to its upper bound
/// in `frictionSteps` steps, E_p between its bounds in `modulusSteps` equal steps of ln E_p. The
/// brute-force scan for the set of parameters that truly meet a request's targets.
template <class Visit>
void scanTheBounds(const CalibrationRequest& r, int frictionSteps, int modulusSteps, Visit visit) {
    for (int i = 0; i <= frictionSteps; ++i) {
        for (int j = 0; j <= modulusSteps; ++j) {
            ParticleParameters p;
            p.frictionDeg = r.bounds.frictionDeg[1] * i / static_cast<double>(frictionSteps);
            p.youngModulusPa = r.bounds.youngModulusPa[0] *
                               std::pow(r.bounds.youngModulusPa[1] / r.bounds.youngModulusPa[0],
                                        j / static_cast<double>(modulusSteps));
            visit(p);
        }
    }
}

/// ν = `poisson` as a target, by the definition the synthetic models measure (the initial
/// slope of the volumetric curve).
inline void targetPoisson(CalibrationRequest& request, double poisson) {
    request.targets.poissonRatio = poisson;
    request.targets.poissonDefinition = PoissonDefinition::Initial;
}

using SyntheticMeasurements = ModelMeasurements<SyntheticModel>;
using CoupledMeasurements = ModelMeasurements<CoupledModel>;
using HardMeasurements = ModelMeasurements<HardModel>;
using HardeningSoilMeasurements = ModelMeasurements<HardeningSoilModel>;

}  // namespace graincal::calibration::testing
