#include "statistics.hpp"

#include <boost/math/distributions/normal.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>

namespace graincal::calibration::detail {

double normalCdf(double x) {
    return boost::math::cdf(boost::math::normal_distribution<double>(), x);
}

double normalQuantile(double p) {
    return boost::math::quantile(boost::math::normal_distribution<double>(), p);
}

double studentQuantile(double p, double degrees) {
    if (!std::isfinite(degrees)) return normalQuantile(p);
    return boost::math::quantile(boost::math::students_t_distribution<double>(degrees), p);
}

double studentCdf(double x, double degrees) {
    if (!std::isfinite(degrees)) return normalCdf(x);
    return boost::math::cdf(boost::math::students_t_distribution<double>(degrees), x);
}

}  // namespace graincal::calibration::detail
