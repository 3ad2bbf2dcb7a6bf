#include "graincal/calibration/correlations.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>
#include <tuple>

#include "graincal/interpretation/janbu.hpp"
#include "graincal/interpretation/linear_regression.hpp"

namespace graincal::calibration {

double Correlation::parameter(std::string_view wanted) const {
    for (const auto& [name, value] : parameters) {
        if (name == wanted) return value;
    }
    throw std::out_of_range("correlation " + name + " has no parameter " + std::string(wanted));
}

namespace {

std::string format(const char* pattern, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, pattern, value);
    return buffer;
}

struct InputAxis {
    const char* name;
    const char* unit;
    const char* symbol;
    double scale;  ///< SI → the reported unit
    double (*get)(const Measurement&);
};

const InputAxis kAxes[] = {
    {"friction_deg", "deg", "φ_μ", 1.0,
     [](const Measurement& m) { return m.request.parameters.frictionDeg; }},
    {"confining_kPa", "kPa", "σ_c", 1e-3,
     [](const Measurement& m) { return m.request.confiningPa; }},
    {"E_MPa", "MPa", "E_p", 1e-6,
     [](const Measurement& m) { return m.request.parameters.youngModulusPa; }},
    {"poisson", "", "ν_p", 1.0,
     [](const Measurement& m) { return m.request.parameters.poissonRatio; }},
    {"rolling_resistance", "", "μ_r", 1.0,
     [](const Measurement& m) { return m.request.parameters.rollingResistance; }},
};

std::string withUnit(double value, const char* unit) {
    const std::string u = unit;
    if (u == "deg") return format("%.4g°", value);
    return u.empty() ? format("%.4g", value) : format("%.4g", value) + " " + u;
}

/// The inputs' ranges over the points fitted, and the words for them.
void describeDomain(std::span<const Measurement> points, Correlation& c) {
    std::string spanned;
    std::string fixed;
    for (const InputAxis& axis : kAxes) {
        double low = 1e300;
        double high = -1e300;
        for (const Measurement& m : points) {
            low = std::min(low, axis.get(m) * axis.scale);
            high = std::max(high, axis.get(m) * axis.scale);
        }
        if (points.empty()) continue;
        if (high > low * (1.0 + 1e-9) + 1e-12) {
            c.ranges.push_back({axis.name, axis.unit, low, high});
            if (!spanned.empty()) spanned += ", ";
            spanned += std::string(axis.symbol) + " in [" + format("%.4g", low) + ", " +
                       format("%.4g", high) + "]" +
                       (std::string(axis.unit).empty() ? "" : " " + std::string(axis.unit));
        } else {
            if (!fixed.empty()) fixed += ", ";
            fixed += std::string(axis.symbol) + " = " + withUnit(low, axis.unit);
        }
    }
    c.validity = spanned.empty() ? "fitted at one point" : "valid for " + spanned;
    if (!fixed.empty()) c.validity += "; at " + fixed;
}

std::vector<Measurement> usable(std::span<const Measurement> measurements,
                                double (*value)(const MacroResponse&)) {
    std::vector<Measurement> kept;
    for (const Measurement& m : measurements) {
        if (m.response.ok && std::isfinite(value(m.response))) kept.push_back(m);
    }
    return kept;
}

Correlation failed(std::string name, std::string equation, std::string message) {
    Correlation c;
    c.name = std::move(name);
    c.equation = std::move(equation);
    c.quality.message = std::move(message);
    return c;
}

std::size_t distinctCount(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return static_cast<std::size_t>(std::unique(values.begin(), values.end()) - values.begin());
}

Correlation correlateFriction(std::span<const Measurement> measurements, const char* name,
                              const char* symbol, double (*value)(const MacroResponse&)) {
    const std::string equation = std::string(symbol) + " = a + b·φ_μ/(c + φ_μ)";
    const std::vector<Measurement> points = usable(measurements, value);
    std::vector<double> x;
    std::vector<double> y;
    for (const Measurement& m : points) {
        x.push_back(m.request.parameters.frictionDeg);
        y.push_back(value(m.response));
    }
    if (distinctCount(x) < 3) return failed(name, equation, "needs tests at three or more φ_μ");
    const RationalSaturationFit fit = fitRationalSaturation(x, y);
    Correlation c;
    c.name = name;
    c.equation = equation + " (the study's a + b·φ_μ/(c + d·φ_μ) with d = 1; a + b at φ_μ → ∞)";
    c.parameters = {{"a", fit.a}, {"b", fit.b}, {"c", fit.c}};
    c.quality = fit.quality;
    describeDomain(points, c);
    return c;
}

using ParameterKey = std::tuple<double, double, double, double>;

ParameterKey keyOf(const ParticleParameters& p) {
    return {p.frictionDeg, p.youngModulusPa, p.poissonRatio, p.rollingResistance};
}

std::string particleText(const ParticleParameters& p) {
    return "φ_μ = " + format("%.4g°", p.frictionDeg) +
           ", E_p = " + format("%.4g MPa", p.youngModulusPa / 1e6) +
           ", ν_p = " + format("%.3g", p.poissonRatio) +
           ", μ_r = " + format("%.3g", p.rollingResistance);
}

/// ln(E/E_p) = α_g + m ln(σ_c/E_p) with one α per group (φ_μ, ν_p, μ_r).
struct ScalingFit {
    bool ok = false;
    double exponent = 0.0;
    std::map<std::tuple<double, double, double>, double> intercepts;
    interpretation::FitQuality quality;
};

std::tuple<double, double, double> groupOf(const ParticleParameters& p) {
    return {p.frictionDeg, p.poissonRatio, p.rollingResistance};
}

ScalingFit fitScaling(const std::vector<Measurement>& points, ModulusDefinition d) {
    ScalingFit fit;
    std::map<std::tuple<double, double, double>, std::vector<double>> ratiosByGroup;
    for (const Measurement& m : points)
        ratiosByGroup[groupOf(m.request.parameters)].push_back(
            std::log(m.request.confiningPa / m.request.parameters.youngModulusPa));
    bool determined = false;
    std::map<std::tuple<double, double, double>, Eigen::Index> column;
    for (auto& [group, ratios] : ratiosByGroup) {
        determined = determined || distinctCount(ratios) >= 2;
        const auto next = static_cast<Eigen::Index>(column.size());
        column[group] = next;
    }
    if (!determined) return fit;
    const auto n = static_cast<Eigen::Index>(points.size());
    const auto groups = static_cast<Eigen::Index>(column.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, groups + 1);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Measurement& m = points[static_cast<std::size_t>(i)];
        const double e = m.request.parameters.youngModulusPa;
        a(i, column[groupOf(m.request.parameters)]) = 1.0;
        a(i, groups) = std::log(m.request.confiningPa / e);
        y[i] = std::log(modulusOf(m.response, d) / e);
    }
    const Eigen::VectorXd beta = a.colPivHouseholderQr().solve(y);
    fit.exponent = beta[groups];
    for (const auto& [group, index] : column)
        fit.intercepts[group] = beta[index];
    // R² of ln E itself (the E_p term adds to both sides).
    std::vector<double> observed(points.size());
    std::vector<double> predicted(points.size());
    const Eigen::VectorXd fitted = a * beta;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const double logE = std::log(points[i].request.parameters.youngModulusPa);
        observed[i] = y[static_cast<Eigen::Index>(i)] + logE;
        predicted[i] = fitted[static_cast<Eigen::Index>(i)] + logE;
    }
    fit.quality =
        interpretation::assessFit(observed, predicted, static_cast<std::size_t>(groups + 1));
    fit.ok = fit.quality.ok;
    return fit;
}

}  // namespace

Correlation correlatePeakFriction(std::span<const Measurement> measurements) {
    return correlateFriction(measurements, "peak_friction", "φ_peak",
                             [](const MacroResponse& r) { return r.peakFrictionDeg; });
}

Correlation correlateResidualFriction(std::span<const Measurement> measurements) {
    return correlateFriction(measurements, "residual_friction", "φ_res",
                             [](const MacroResponse& r) { return r.residualFrictionDeg; });
}

std::vector<Correlation> correlateJanbu(std::span<const Measurement> measurements) {
    const std::vector<Measurement> points = usable(measurements, [](const MacroResponse& r) {
        return r.initialModulusPa > 0.0 ? r.initialModulusPa : NAN;
    });
    std::map<ParameterKey, std::vector<Measurement>> groups;
    for (const Measurement& m : points)
        groups[keyOf(m.request.parameters)].push_back(m);

    std::vector<Correlation> out;
    // (E_p, ν_p, μ_r) → (φ_μ, K, n) of each Janbu fit.
    std::map<std::tuple<double, double, double>, std::vector<std::tuple<double, double, double>>>
        families;
    std::map<std::tuple<double, double, double>, std::vector<Measurement>> familyPoints;
    for (const auto& [key, group] : groups) {
        std::vector<double> stress;
        std::vector<double> modulus;
        for (const Measurement& m : group) {
            stress.push_back(m.request.confiningPa);
            modulus.push_back(m.response.initialModulusPa);
        }
        if (distinctCount(stress) < 2) continue;
        const interpretation::JanbuFit fit = interpretation::fitJanbu(stress, modulus);
        if (!fit.quality.ok) continue;
        Correlation c;
        c.name = "janbu_initial_modulus";
        c.equation = "E_i/p_a = K·(σ_c/p_a)^n, p_a = 101.325 kPa (" +
                     particleText(group.front().request.parameters) + ")";
        c.parameters = {{"K", fit.modulusNumber}, {"n", fit.stressExponent}};
        c.quality = fit.quality;
        describeDomain(group, c);
        out.push_back(c);
        const ParticleParameters& p = group.front().request.parameters;
        const std::tuple<double, double, double> family = {p.youngModulusPa, p.poissonRatio,
                                                           p.rollingResistance};
        families[family].emplace_back(p.frictionDeg, fit.modulusNumber, fit.stressExponent);
        familyPoints[family].insert(familyPoints[family].end(), group.begin(), group.end());
    }
    for (const auto& [family, fits] : families) {
        if (fits.size() < 2) continue;
        std::vector<double> friction;
        std::vector<double> logFriction;
        std::vector<double> k;
        std::vector<double> n;
        for (const auto& [f, kk, nn] : fits) {
            friction.push_back(f);
            logFriction.push_back(std::log(f + 1.0));
            k.push_back(kk);
            n.push_back(nn);
        }
        const interpretation::LinearFit kLine = interpretation::fitLine(friction, k);
        const interpretation::LinearFit nLine = interpretation::fitLine(logFriction, n);
        Correlation kc;
        kc.name = "janbu_K";
        kc.equation = "K = a + b·φ_μ (the study's eq. 4.15 has a = 0)";
        kc.parameters = {{"a", kLine.intercept}, {"b", kLine.slope}};
        kc.quality = kLine.quality;
        describeDomain(familyPoints[family], kc);
        out.push_back(kc);
        Correlation nc;
        nc.name = "janbu_n";
        nc.equation = "n = a − b·ln(φ_μ + 1) (the study's eq. 4.16)";
        nc.parameters = {{"a", nLine.intercept}, {"b", -nLine.slope}};
        nc.quality = nLine.quality;
        describeDomain(familyPoints[family], nc);
        out.push_back(nc);
    }
    return out;
}

Correlation correlatePoisson(std::span<const Measurement> measurements) {
    const std::vector<Measurement> points =
        usable(measurements, [](const MacroResponse& r) { return r.poissonRatio; });
    std::vector<double> friction;
    std::vector<double> stress;
    for (const Measurement& m : points) {
        friction.push_back(m.request.parameters.frictionDeg);
        stress.push_back(m.request.confiningPa);
    }
    const bool withFriction = distinctCount(friction) >= 2;
    const bool withStress = distinctCount(stress) >= 2;
    std::string equation = "ν = a";
    if (withFriction) equation += " + b·φ_μ";
    if (withStress) equation += " + c·ln(σ_c/p_a), p_a = 101.325 kPa";
    if (!withFriction && !withStress)
        return failed("poisson", "ν = a + b·φ_μ + c·ln(σ_c/p_a)",
                      "needs tests at two or more φ_μ or confining stresses");
    const Eigen::Index columns = 1 + (withFriction ? 1 : 0) + (withStress ? 1 : 0);
    const auto n = static_cast<Eigen::Index>(points.size());
    if (n <= columns) return failed("poisson", equation, "needs more tests than parameters");
    Eigen::MatrixXd a(n, columns);
    Eigen::VectorXd y(n);
    for (Eigen::Index i = 0; i < n; ++i) {
        const Measurement& m = points[static_cast<std::size_t>(i)];
        Eigen::Index j = 0;
        a(i, j++) = 1.0;
        if (withFriction) a(i, j++) = m.request.parameters.frictionDeg;
        if (withStress)
            a(i, j++) = std::log(m.request.confiningPa / interpretation::kAtmosphericPressurePa);
        y[i] = m.response.poissonRatio;
    }
    const Eigen::VectorXd beta = a.colPivHouseholderQr().solve(y);
    Correlation c;
    c.name = "poisson";
    c.equation = equation;
    Eigen::Index j = 0;
    c.parameters.emplace_back("a", beta[j++]);
    if (withFriction) c.parameters.emplace_back("b", beta[j++]);
    if (withStress) c.parameters.emplace_back("c", beta[j++]);
    const Eigen::VectorXd fitted = a * beta;
    c.quality = interpretation::assessFit(
        std::span<const double>(y.data(), static_cast<std::size_t>(n)),
        std::span<const double>(fitted.data(), static_cast<std::size_t>(n)),
        static_cast<std::size_t>(columns));
    describeDomain(points, c);
    return c;
}

Correlation correlateStiffnessScaling(std::span<const Measurement> measurements,
                                      ModulusDefinition modulus) {
    const std::string name = modulus == ModulusDefinition::Initial ? "stiffness_scaling_initial"
                                                                   : "stiffness_scaling_secant50";
    const std::string symbol = modulus == ModulusDefinition::Initial ? "E_i" : "E50";
    const std::string equation = symbol + "/E_p = A·(σ_c/E_p)^m, i.e. " + symbol +
                                 " ∝ E_p^(1−m)·σ_c^m, one A per (φ_μ, ν_p, μ_r)";
    std::vector<Measurement> points;
    for (const Measurement& m : measurements) {
        const double e = modulusOf(m.response, modulus);
        if (m.response.ok && e > 0.0 && std::isfinite(e) && m.request.confiningPa > 0.0 &&
            m.request.parameters.youngModulusPa > 0.0)
            points.push_back(m);
    }
    const ScalingFit fit = fitScaling(points, modulus);
    if (!fit.ok)
        return failed(name, equation,
                      "needs, at some φ_μ, tests at two or more σ_c/E_p (E_p or σ_c varied)");
    Correlation c;
    c.name = name;
    c.equation = equation;
    c.parameters.emplace_back("m", fit.exponent);
    for (const auto& [group, alpha] : fit.intercepts) {
        const auto& [f, nu, mu] = group;
        c.parameters.emplace_back("A(φ_μ = " + format("%.4g°", f) + ", ν_p = " +
                                      format("%.3g", nu) + ", μ_r = " + format("%.3g", mu) + ")",
                                  std::exp(alpha));
    }
    c.quality = fit.quality;
    describeDomain(points, c);

    // Leave each E_p out: predict its tests (mean over seeds per parameters and stress).
    std::vector<double> moduli;
    for (const Measurement& m : points)
        moduli.push_back(m.request.parameters.youngModulusPa);
    std::sort(moduli.begin(), moduli.end());
    moduli.erase(std::unique(moduli.begin(), moduli.end()), moduli.end());
    if (moduli.size() < 2) return c;
    for (double heldOut : moduli) {
        std::vector<Measurement> rest;
        std::map<std::tuple<double, double, double, double>, std::vector<double>> held;
        for (const Measurement& m : points) {
            const ParticleParameters& p = m.request.parameters;
            if (p.youngModulusPa == heldOut) {
                held[{p.frictionDeg, p.poissonRatio, p.rollingResistance, m.request.confiningPa}]
                    .push_back(modulusOf(m.response, modulus));
            } else {
                rest.push_back(m);
            }
        }
        const ScalingFit partial = fitScaling(rest, modulus);
        if (!partial.ok) continue;
        for (const auto& [key, values] : held) {
            const auto& [f, nu, mu, stress] = key;
            const auto intercept = partial.intercepts.find({f, nu, mu});
            if (intercept == partial.intercepts.end()) continue;
            double measured = 0.0;
            for (double v : values)
                measured += v;
            measured /= static_cast<double>(values.size());
            const double predicted = heldOut * std::exp(intercept->second) *
                                     std::pow(stress / heldOut, partial.exponent);
            CorrelationCheck check;
            check.predicted = predicted;
            check.measured = measured;
            check.relativeError = predicted / measured - 1.0;
            check.description = "E_p = " + format("%.4g MPa", heldOut / 1e6) +
                                " left out (φ_μ = " + format("%.4g°", f) +
                                ", σ_c = " + format("%.4g kPa", stress / 1e3) + "): predicted " +
                                symbol + " = " + format("%.4g MPa", predicted / 1e6) +
                                " from m = " + format("%.3f", partial.exponent) + ", measured " +
                                format("%.4g MPa", measured / 1e6) + " (" +
                                format("%+.1f %%", 100.0 * check.relativeError) + ")";
            c.checks.push_back(check);
        }
    }
    return c;
}

std::vector<Correlation> fitCorrelations(std::span<const Measurement> measurements) {
    std::vector<Correlation> all;
    all.push_back(correlatePeakFriction(measurements));
    all.push_back(correlateResidualFriction(measurements));
    for (Correlation& c : correlateJanbu(measurements))
        all.push_back(std::move(c));
    all.push_back(correlatePoisson(measurements));
    all.push_back(correlateStiffnessScaling(measurements, ModulusDefinition::Initial));
    all.push_back(correlateStiffnessScaling(measurements, ModulusDefinition::Secant50));
    std::vector<Correlation> supported;
    for (Correlation& c : all) {
        if (c.quality.ok) supported.push_back(std::move(c));
    }
    return supported;
}

}  // namespace graincal::calibration
