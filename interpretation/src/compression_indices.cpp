#include "graincal/interpretation/compression_indices.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/interpretation/argument_checks.hpp"
#include "graincal/interpretation/linear_regression.hpp"

namespace graincal::interpretation {

namespace {

// One doubling of stress: κ is read at least this far (in log10 σ) below the bend.
const double kRecompressionMargin = std::log10(2.0);
constexpr int kBreakpointSamples = 1000;
constexpr std::size_t kMinimumRecompressionStages = 3;

/// Stages kept for the reading, their log10 σ and c = sign · y, which grows with compression
/// whether y is the strain (sign +1) or the void ratio (sign −1).
struct Stages {
    double sign = 1.0;
    std::vector<std::size_t> index;
    std::vector<double> logStress;
    std::vector<double> compression;
};

/// Continuous two-segment least squares, c = a + b x + d · max(0, x − x_b), with the breakpoint
/// scanned between the second and the second-to-last stage; returns the best x_b.
double hingeBreakpoint(const Stages& stages) {
    const std::size_t n = stages.logStress.size();
    const double first = stages.logStress[1];
    const double last = stages.logStress[n - 2];
    double bestBreak = first;
    double bestSse = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kBreakpointSamples; ++k) {
        const double xb = first + (last - first) * k / kBreakpointSamples;
        Eigen::MatrixXd basis(n, 3);
        Eigen::VectorXd c(n);
        for (std::size_t i = 0; i < n; ++i) {
            const double x = stages.logStress[i];
            basis.row(static_cast<Eigen::Index>(i)) << 1.0, x, std::max(0.0, x - xb);
            c[static_cast<Eigen::Index>(i)] = stages.compression[i];
        }
        const Eigen::VectorXd coefficients = basis.colPivHouseholderQr().solve(c);
        const double sse = (basis * coefficients - c).squaredNorm();
        if (sse < bestSse) {
            bestSse = sse;
            bestBreak = xb;
        }
    }
    return bestBreak;
}

/// The least-squares line of c over the given stages, as a line in the curve's own variable
/// y = sign · c, anchored at the stages' mean log stress.
SemiLogLine ownLine(std::span<const double> logStress, const LinearFit& fit, double sign) {
    double meanX = 0.0;
    for (double x : logStress)
        meanX += x;
    meanX /= static_cast<double>(logStress.size());
    SemiLogLine line;
    line.slopePerDecade = sign * fit.slope;
    line.anchorStressPa = std::pow(10.0, meanX);
    line.anchorValue = sign * (fit.intercept + fit.slope * meanX);
    return line;
}

CompressionIndices readIndices(const Stages& stages, std::size_t window) {
    CompressionIndices result;
    const std::size_t n = stages.logStress.size();
    if (n < window + 2) {
        result.message = "only " + std::to_string(n) + " usable stages; at least " +
                         std::to_string(window + 2) + " are needed";
        return result;
    }
    const std::span<const double> x(stages.logStress);
    const std::span<const double> c(stages.compression);

    std::size_t steepestFirst = 0;
    LinearFit steepest;
    steepest.slope = -std::numeric_limits<double>::infinity();
    for (std::size_t first = 0; first + window <= n; ++first) {
        const LinearFit fit = fitLine(x.subspan(first, window), c.subspan(first, window));
        if (fit.quality.ok && fit.slope > steepest.slope) {
            steepest = fit;
            steepestFirst = first;
        }
    }
    const double breakpoint = hingeBreakpoint(stages);
    result.breakStressPa = std::pow(10.0, breakpoint);

    std::size_t recompressionCount = 0;
    while (recompressionCount < steepestFirst &&
           x[recompressionCount] <= breakpoint - kRecompressionMargin) {
        ++recompressionCount;
    }
    if (recompressionCount < kMinimumRecompressionStages) {
        recompressionCount = 0;
        while (recompressionCount < steepestFirst && x[recompressionCount] <= breakpoint) {
            ++recompressionCount;
        }
        recompressionCount = std::max<std::size_t>(recompressionCount, 2);
    }
    const LinearFit recompression =
        fitLine(x.subspan(0, recompressionCount), c.subspan(0, recompressionCount));

    result.virginLine = ownLine(x.subspan(steepestFirst, window), steepest, stages.sign);
    result.recompressionLine =
        ownLine(x.subspan(0, recompressionCount), recompression, stages.sign);
    result.virginCompressionIndex = steepest.slope;
    result.recompressionIndex = recompression.slope;
    result.virginQuality = steepest.quality;
    result.recompressionQuality = recompression.quality;
    result.virginFirstStage = stages.index[steepestFirst];
    result.virginLastStage = stages.index[steepestFirst + window - 1];
    result.recompressionFirstStage = stages.index[0];
    result.recompressionLastStage = stages.index[recompressionCount - 1];
    result.ok = result.virginCompressionIndex > 0.0 && recompression.quality.ok &&
                steepestFirst >= kMinimumRecompressionStages - 1;
    if (!(result.virginCompressionIndex > 0.0)) {
        result.message = "the curve never compresses: no virgin line";
    } else if (steepestFirst < kMinimumRecompressionStages - 1) {
        result.message =
            "the curve is steepest at its start: no recompression part precedes a virgin line";
    } else if (!recompression.quality.ok) {
        result.message = recompression.quality.message;
    }
    return result;
}

void validate(std::span<const double> verticalStressPa, std::string_view valueName,
              std::span<const double> values, std::size_t virginWindow) {
    detail::requireSameLength("verticalStressPa", verticalStressPa, valueName, values);
    if (virginWindow < 2) {
        throw std::invalid_argument("virginWindow = " + std::to_string(virginWindow) +
                                    " must be at least 2 stages");
    }
    detail::requireAtLeast("verticalStressPa", verticalStressPa, virginWindow + 2,
                           "to read a recompression and a virgin line");
    detail::requirePositive("verticalStressPa", verticalStressPa);
    detail::requireIncreasing("verticalStressPa", verticalStressPa);
    detail::requireFinite(valueName, values);
}

/// The stages whose y (`valueName`) `keep` admits, once the arguments are checked.
template <class Keep>
Stages readStages(std::span<const double> verticalStressPa, std::string_view valueName,
                  std::span<const double> values, std::size_t virginWindow, double sign,
                  Keep keep) {
    validate(verticalStressPa, valueName, values, virginWindow);
    Stages stages;
    stages.sign = sign;
    for (std::size_t i = 0; i < verticalStressPa.size(); ++i) {
        if (!keep(values[i])) continue;
        stages.index.push_back(i);
        stages.logStress.push_back(std::log10(verticalStressPa[i]));
        stages.compression.push_back(sign * values[i]);
    }
    return stages;
}

}  // namespace

double SemiLogLine::valueAt(double stressPa) const {
    return anchorValue + slopePerDecade * (std::log10(stressPa) - std::log10(anchorStressPa));
}

double SemiLogLine::stressAt(double value) const {
    return anchorStressPa * std::pow(10.0, (value - anchorValue) / slopePerDecade);
}

CompressionIndices strainCompressionIndices(std::span<const double> verticalStressPa,
                                            std::span<const double> verticalStrain,
                                            std::size_t virginWindow) {
    const Stages stages = readStages(verticalStressPa, "verticalStrain", verticalStrain,
                                     virginWindow, 1.0, [](double) { return true; });
    return readIndices(stages, virginWindow);
}

CompressionIndices voidRatioCompressionIndices(std::span<const double> verticalStressPa,
                                               std::span<const double> voidRatio,
                                               std::size_t virginWindow) {
    const Stages stages = readStages(verticalStressPa, "voidRatio", voidRatio, virginWindow, -1.0,
                                     [](double e) { return e > 0.0; });
    CompressionIndices result = readIndices(stages, virginWindow);
    if (stages.index.size() < verticalStressPa.size()) {
        const std::string note = std::to_string(verticalStressPa.size() - stages.index.size()) +
                                 " stages with e <= 0 left out";
        result.message = result.message.empty() ? note : result.message + "; " + note;
    }
    return result;
}

}  // namespace graincal::interpretation
