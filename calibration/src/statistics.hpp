#pragma once
// The distributions the calibration's verdicts and intervals rest on (Boost.Math): the standard
// normal and Student's t with a possibly fractional number of degrees of freedom (the effective
// degrees of freedom of a pooled variance, Satterthwaite-style).

namespace graincal::calibration::detail {

/// Φ(x).
double normalCdf(double x);
/// Φ⁻¹(p), 0 < p < 1.
double normalQuantile(double p);
/// The p-quantile of Student's t with `degrees` > 0 degrees of freedom (∞: the normal's).
double studentQuantile(double p, double degrees);
/// P(T ≤ x) for Student's t with `degrees` > 0 degrees of freedom (∞: the normal's).
double studentCdf(double x, double degrees);

}  // namespace graincal::calibration::detail
