#pragma once
// Argument checks shared by the public functions. Unusable input (arrays that do not pair up,
// too few points for the parameters, values where a logarithm or a ratio is taken that make no
// sense) is a programming error of the caller and throws std::invalid_argument naming the
// argument; merely ugly data (noise, a curve that does not soften) never throws.

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace graincal::interpretation::detail {

/// Six significant digits, for messages (std::to_string would print 1e-9 as 0.000000).
std::string formatNumber(double value);

void requireSameLength(std::string_view firstName, std::span<const double> first,
                       std::string_view secondName, std::span<const double> second);

void requireAtLeast(std::string_view name, std::span<const double> values, std::size_t minimum,
                    std::string_view why);

void requireFinite(std::string_view name, std::span<const double> values);

void requirePositive(std::string_view name, std::span<const double> values);

void requirePositive(std::string_view name, double value);

void requireIncreasing(std::string_view name, std::span<const double> values);

}  // namespace graincal::interpretation::detail
