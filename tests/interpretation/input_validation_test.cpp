#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "graincal/interpretation/curve_interpretation.hpp"

namespace graincal::interpretation {
namespace {

/// Runs `call`, expects std::invalid_argument, and returns its message.
std::string invalidArgumentMessage(const std::function<void()>& call) {
    try {
        call();
    } catch (const std::invalid_argument& error) {
        return error.what();
    }
    ADD_FAILURE() << "no std::invalid_argument thrown";
    return {};
}

void expectNamed(const std::function<void()>& call, const std::string& name) {
    const std::string message = invalidArgumentMessage(call);
    EXPECT_NE(message.find(name), std::string::npos)
        << "message \"" << message << "\" does not name " << name;
}

const std::vector<double> kSix = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
const std::vector<double> kFive = {0.0, 0.01, 0.02, 0.03, 0.04};

TEST(InputValidation, CurveFitsNameMismatchedArrays) {
    expectNamed([] { fitDeviatorCurve(kSix, kFive); }, "deviatorPa");
    expectNamed([] { fitVolumetricCurve(kFive, kSix); }, "volumetricStrain");
}

TEST(InputValidation, CurveFitsNeedMorePointsThanParameters) {
    const std::string message = invalidArgumentMessage([] { fitDeviatorCurve(kFive, kFive); });
    EXPECT_NE(message.find("axialStrain"), std::string::npos) << message;
    EXPECT_NE(message.find("at least 6"), std::string::npos) << message;
    expectNamed([] { fitVolumetricCurve(kFive, kFive); }, "axialStrain");
}

TEST(InputValidation, CurveFitsRejectNonFiniteValuesAndNoPositiveStrain) {
    std::vector<double> strain = kSix;
    strain[3] = std::numeric_limits<double>::quiet_NaN();
    expectNamed([&] { fitDeviatorCurve(strain, kSix); }, "axialStrain[3]");
    const std::vector<double> zeros(6, 0.0);
    expectNamed([&] { fitDeviatorCurve(zeros, kSix); }, "axialStrain");
    expectNamed([] { describeDeviatorCurve(DeviatorModel{}, 0.0); }, "maximumStrain");
}

TEST(InputValidation, JanbuNamesNonPositiveStressModulusAndPressure) {
    const std::vector<double> stress = {1e3, 0.0, 3e3};
    const std::vector<double> modulus = {1e6, 2e6, 3e6};
    expectNamed([&] { fitJanbu(stress, modulus); }, "stressPa[1]");
    expectNamed([&] { fitJanbu(modulus, stress); }, "modulusPa[1]");
    expectNamed([&] { fitJanbu(modulus, modulus, -1.0); }, "atmosphericPressurePa");
    expectNamed([&] { fitJanbu(std::vector<double>{1e3}, std::vector<double>{1e6}); }, "stressPa");
    expectNamed([&] { fitJanbu(stress, kFive); }, "modulusPa");
}

TEST(InputValidation, MohrCoulombAndFrictionNameTheirStresses) {
    const std::vector<double> sigma3 = {100e3, 200e3};
    expectNamed([&] { fitMohrCoulomb(sigma3, std::vector<double>{300e3}); }, "sigma1Pa");
    expectNamed([&] { fitMohrCoulomb(sigma3, std::vector<double>{300e3, 150e3}); }, "sigma1Pa[1]");
    expectNamed([&] { fitMohrCoulomb(std::vector<double>{0.0}, std::vector<double>{1.0}); },
                "sigma3Pa");
    expectNamed([] { mobilisedFrictionAngleDeg(50e3, 100e3); }, "sigma1Pa");
    expectNamed([] { mobilisedFrictionAngleDeg(50e3, 0.0); }, "sigma3Pa");
    expectNamed([] { mobilisedFrictionAngleFromDeviatorDeg(-1.0, 100e3); }, "deviatorPa");
}

TEST(InputValidation, OedometerFunctionsNameTheirArrays) {
    const std::vector<double> stress = {1e3, 2e3, 4e3, 8e3, 16e3, 32e3};
    const std::vector<double> unsorted = {1e3, 2e3, 2e3, 8e3, 16e3, 32e3};
    expectNamed([&] { strainCompressionIndices(stress, kFive); }, "verticalStrain");
    expectNamed([&] { strainCompressionIndices(unsorted, kSix); }, "verticalStressPa");
    expectNamed([&] { voidRatioCompressionIndices(kFive, kFive); }, "verticalStressPa");
    expectNamed([&] { strainCompressionIndices(stress, kSix, 1); }, "virginWindow");
    expectNamed([&] { pachecoSilvaFromStrain(stress, kFive, SemiLogLine{}); }, "verticalStrain");
    expectNamed([&] { oedometricModuli(stress, kFive); }, "verticalStrain");
    expectNamed([&] { earthPressureCoefficients(stress, kFive); }, "lateralStressPa");
    expectNamed([&] { flagSoftGrains(stress, kSix, kFive); }, "overlapRatio");
    expectNamed([&] { flagSoftGrains(stress, kFive, {}); }, "voidRatio");
    expectNamed([&] { flagSoftGrains(stress, kSix, {}, 0.0); }, "overlapLimit");

    OedometerCurve curve;
    curve.verticalStressPa = stress;
    curve.verticalStrain = kSix;
    curve.voidRatio = kFive;
    expectNamed([&] { interpretOedometer(curve); }, "voidRatio");
}

TEST(InputValidation, ElasticityConversionsNameTheirModuli) {
    expectNamed([] { elasticityFromModulusRatio(0.0, 1e6); }, "planeStrainModulusPa");
    expectNamed([] { elasticityFromModulusRatio(1e6, -1.0); }, "oedometricModulusPa");
    expectNamed([] { elasticityFromYoungAndPoisson(1e6, 0.5); }, "poissonRatio");
    expectNamed([] { elasticityFromBiaxialSlopes(1e6, std::nan("")); }, "lateralStrainRatio");
}

TEST(InputValidation, LinesNameTheirArrays) {
    expectNamed([] { fitLine(kSix, kFive); }, "y");
    expectNamed([] { fitLine(std::vector<double>{1.0}, std::vector<double>{1.0}); }, "x");
}

}  // namespace
}  // namespace graincal::interpretation
