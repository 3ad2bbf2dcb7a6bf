#pragma once
// Goodness of fit, shared by every fitted model of the library, and the parsimony rule that
// decides between a model and a richer one nested in it.
//
// R² is the coefficient of determination on the data that were fitted,
//     R² = 1 − SSE / SST,   SSE = Σ (y_i − ŷ_i)²,   SST = Σ (y_i − ȳ)²,
// so it can be negative for a model worse than the mean (e.g. a line forced through the origin).

#include <cstddef>
#include <limits>
#include <span>
#include <string>

namespace graincal::interpretation {

struct FitQuality {
    /// The fit produced finite parameters that describe the data; false means "do not use",
    /// and `message` says why.
    bool ok = false;
    double rSquared = std::numeric_limits<double>::quiet_NaN();
    /// Root-mean-square residual, in the units of the fitted quantity.
    double rootMeanSquareError = std::numeric_limits<double>::quiet_NaN();
    std::size_t pointCount = 0;
    std::size_t parameterCount = 0;
    std::string message;
};

/// R² of `predicted` against `observed`; NaN when the observations have no spread.
double coefficientOfDetermination(std::span<const double> observed,
                                  std::span<const double> predicted);

/// Builds a FitQuality (R², RMSE, counts) from observations and the model's predictions.
FitQuality assessFit(std::span<const double> observed, std::span<const double> predicted,
                     std::size_t parameterCount);

/// Parsimony rule (Schwarz's Bayesian information criterion, written with R² because both
/// fits share SST): the richer model, with `extraParameters` more than the simpler one it
/// contains, is worth reporting only when
///     n · ln[(1 − R²_rich) / (1 − R²_simple)] + extraParameters · ln n < 0,
/// i.e. its unexplained variance must fall by more than a factor n^(−k/n) (for n = 100 points
/// and 3 extra parameters: by more than 13 %). Fitting noise alone lowers SSE by ≈ k σ² on
/// average, which this rule rejects, while a real peak or dilation lowers it by far more.
bool richerModelIsJustified(const FitQuality& simple, const FitQuality& rich,
                            std::size_t extraParameters);

}  // namespace graincal::interpretation
