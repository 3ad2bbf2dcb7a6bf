#include "graincal/interpretation/argument_checks.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace graincal::interpretation::detail {

std::string formatNumber(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

void requireSameLength(std::string_view firstName, std::span<const double> first,
                       std::string_view secondName, std::span<const double> second) {
    if (first.size() != second.size()) {
        throw std::invalid_argument(
            std::string(firstName) + " has " + std::to_string(first.size()) + " values but " +
            std::string(secondName) + " has " + std::to_string(second.size()));
    }
}

void requireAtLeast(std::string_view name, std::span<const double> values, std::size_t minimum,
                    std::string_view why) {
    if (values.size() < minimum) {
        throw std::invalid_argument(std::string(name) + " has " + std::to_string(values.size()) +
                                    " values; at least " + std::to_string(minimum) +
                                    " are needed " + std::string(why));
    }
}

void requireFinite(std::string_view name, std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!std::isfinite(values[i])) {
            throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) +
                                        "] is not a finite number");
        }
    }
}

void requirePositive(std::string_view name, std::span<const double> values) {
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (!(values[i] > 0.0) || !std::isfinite(values[i])) {
            throw std::invalid_argument(std::string(name) + "[" + std::to_string(i) + "] = " +
                                        formatNumber(values[i]) + " must be positive and finite");
        }
    }
}

void requirePositive(std::string_view name, double value) {
    if (!(value > 0.0) || !std::isfinite(value)) {
        throw std::invalid_argument(std::string(name) + " = " + formatNumber(value) +
                                    " must be positive and finite");
    }
}

void requireIncreasing(std::string_view name, std::span<const double> values) {
    for (std::size_t i = 1; i < values.size(); ++i) {
        if (!(values[i] > values[i - 1])) {
            throw std::invalid_argument(std::string(name) +
                                        " must increase from one stage to the "
                                        "next, but [" +
                                        std::to_string(i) + "] = " + formatNumber(values[i]) +
                                        " follows " + formatNumber(values[i - 1]));
        }
    }
}

}  // namespace graincal::interpretation::detail
