#include "graincal/interpretation/soft_grains.hpp"

#include <limits>
#include <string>

#include "graincal/interpretation/argument_checks.hpp"

namespace graincal::interpretation {

std::vector<SoftGrainFlag> flagSoftGrains(std::span<const double> verticalStressPa,
                                          std::span<const double> voidRatio,
                                          std::span<const double> overlapRatio,
                                          double overlapLimit) {
    detail::requireSameLength("verticalStressPa", verticalStressPa, "voidRatio", voidRatio);
    if (!overlapRatio.empty()) {
        detail::requireSameLength("verticalStressPa", verticalStressPa, "overlapRatio",
                                  overlapRatio);
    }
    detail::requireFinite("voidRatio", voidRatio);
    detail::requireFinite("overlapRatio", overlapRatio);
    detail::requirePositive("overlapLimit", overlapLimit);
    std::vector<SoftGrainFlag> flags;
    for (std::size_t i = 0; i < verticalStressPa.size(); ++i) {
        const double overlap =
            overlapRatio.empty() ? std::numeric_limits<double>::quiet_NaN() : overlapRatio[i];
        SoftGrainFlag flag;
        flag.stage = i;
        flag.verticalStressPa = verticalStressPa[i];
        flag.voidRatio = voidRatio[i];
        flag.overlapRatio = overlap;
        flag.voidRatioNonPositive = !(voidRatio[i] > 0.0);
        flag.overlapTooLarge = overlap > overlapLimit;
        if (!flag.voidRatioNonPositive && !flag.overlapTooLarge) continue;
        flag.message = "stage " + std::to_string(i) +
                       " (σ_v = " + detail::formatNumber(verticalStressPa[i] / 1e3) + " kPa): ";
        if (flag.voidRatioNonPositive) {
            flag.message += "nominal void ratio " + detail::formatNumber(voidRatio[i]) + " <= 0";
        }
        if (flag.overlapTooLarge) {
            if (flag.voidRatioNonPositive) flag.message += "; ";
            flag.message += "mean overlap " + detail::formatNumber(100.0 * overlap) +
                            " % of the mean radius > " +
                            detail::formatNumber(100.0 * overlapLimit) + " %";
        }
        flag.message += ": the particles are too soft for this stress (raise E_p)";
        flags.push_back(flag);
    }
    return flags;
}

}  // namespace graincal::interpretation
