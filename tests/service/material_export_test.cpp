// The material export, from a calibration's request and answer: the graincal spec runs the
// parameters found at the reference stress; the LIGGGHTS block carries E in Pa and tan φ_μ;
// every text says the profile it was calibrated under, and a code of another profile, an
// unsettled answer or a law the export does not cover are said or refused.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <string>

#include "graincal/calibration/request_spec.hpp"
#include "graincal/engine/contact_laws/contact.hpp"
#include "graincal/export/material_export.hpp"
#include "graincal/lab/runner.hpp"

namespace graincal::service {
namespace {

using nlohmann::json;

json request() {
    return {{"targets", {{"friction_deg", 28}, {"E_MPa", 25}, {"reference_confining_kPa", 200}}},
            {"sample", {{"width_mm", 15}, {"height_mm", 30}, {"porosity", 0.185}}},
            {"walls", {{"stiffness_factor", 4}}},
            {"material", {{"restitution_normal", 0.4}}}};
}

json answer(const std::string& status = "converged") {
    return {{"status", status},
            {"parameters",
             {{"friction_deg", 35.0},
              {"E_MPa", 2000.0},
              {"poisson", 0.2},
              {"rolling_resistance", 0.0}}}};
}

// The numbers after `key` on the line that names it.
std::vector<double> numbersAfter(const std::string& text, const std::string& key) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        if (line.starts_with("#")) continue;
        const std::size_t at = line.find(key);
        if (at == std::string::npos) continue;
        std::vector<double> values;
        std::istringstream rest(line.substr(at + key.size()));
        std::string word;
        while (rest >> word) {
            try {
                std::size_t used = 0;
                const double value = std::stod(word, &used);
                if (used == word.size()) values.push_back(value);
            } catch (const std::invalid_argument&) {
            }
        }
        return values;
    }
    return {};
}

TEST(MaterialExport, GraincalSpecRunsTheParametersAtTheReferenceStress) {
    const MaterialExport out = exportMaterial(7, request(), answer(), MaterialFormat::graincal);
    const json spec = json::parse(out.text);
    EXPECT_EQ(spec["test"], "biaxial");
    EXPECT_EQ(spec["material"]["friction_deg"], 35.0);
    EXPECT_EQ(spec["material"]["E_MPa"], 2000.0);
    EXPECT_EQ(spec["material"]["poisson"], 0.2);
    EXPECT_EQ(spec["material"]["restitution_normal"], 0.4);
    EXPECT_EQ(spec["confining_kPa"], json::array({200.0}));
    EXPECT_EQ(spec["sample"]["width_mm"], 15.0);
    EXPECT_EQ(spec["walls"]["stiffness_factor"], 4.0);
    // It is a lab spec graincal takes as it is: canonical already.
    EXPECT_EQ(lab::canonicalLabSpec(spec), spec);
    EXPECT_EQ(out.mediaType, "application/json");
    EXPECT_EQ(out.filename, "graincal-calibration-7-graincal.json");
    EXPECT_EQ(out.profile, "graincal");
    EXPECT_TRUE(out.warnings.empty());
}

TEST(MaterialExport, LiggghtsBlockGivesPascalsAndTheTangentOfTheFrictionAngle) {
    const MaterialExport out = exportMaterial(7, request(), answer(), MaterialFormat::liggghts);
    // 2000 MPa grains and walls four times stiffer, in Pa.
    EXPECT_EQ(numbersAfter(out.text, "youngsModulus peratomtype"), (std::vector<double>{2e9, 8e9}));
    EXPECT_EQ(numbersAfter(out.text, "poissonsRatio peratomtype"), (std::vector<double>{0.2, 0.2}));
    // tan 35° = 0.70020753820971; a 2 x 2 matrix after the number of types.
    const std::vector<double> friction =
        numbersAfter(out.text, "coefficientFriction peratomtypepair");
    ASSERT_EQ(friction.size(), 5u);
    EXPECT_EQ(friction[0], 2.0);
    for (std::size_t k = 1; k < 5; ++k)
        EXPECT_NEAR(friction[k], 0.70020753820971, 1e-9);
    EXPECT_EQ(numbersAfter(out.text, "coefficientRestitution peratomtypepair"),
              (std::vector<double>{2, 0.4, 0.4, 0.4, 0.4}));
    EXPECT_EQ(numbersAfter(out.text, "coefficientRollingFriction peratomtypepair"),
              (std::vector<double>{2, 0, 0, 0, 0}));
    EXPECT_NE(out.text.find("pair_style gran model hertz tangential history\n"), std::string::npos)
        << out.text;
    // LIGGGHTS damps both directions with one restitution: 0.4 normal, graincal's 0.5 tangential.
    ASSERT_EQ(out.warnings.size(), 2u);
    EXPECT_NE(out.warnings[0].find("\"graincal\" contact-law profile"), std::string::npos);
    EXPECT_NE(out.warnings[1].find("tangential restitution 0.5"), std::string::npos);
    EXPECT_NE(out.text.find("# WARNING: " + out.warnings[1]), std::string::npos);
}

TEST(MaterialExport, RollingResistanceSelectsTheElasticPlasticModel) {
    json found = answer();
    found["parameters"]["rolling_resistance"] = 0.1;
    const MaterialExport liggghts = exportMaterial(7, request(), found, MaterialFormat::liggghts);
    EXPECT_EQ(numbersAfter(liggghts.text, "coefficientRollingFriction peratomtypepair"),
              (std::vector<double>{2, 0.1, 0.1, 0.1, 0.1}));
    EXPECT_NE(liggghts.text.find("rolling_friction epsd\n"), std::string::npos) << liggghts.text;
    const MaterialExport yade = exportMaterial(7, request(), found, MaterialFormat::yade);
    EXPECT_NE(yade.text.find("eta=0.05"), std::string::npos) << yade.text;
    EXPECT_NE(yade.text.find("includeMoment=True"), std::string::npos);
}

TEST(MaterialExport, YadeTextNamesBothMaterialsInSiUnits) {
    const MaterialExport out = exportMaterial(7, request(), answer(), MaterialFormat::yade);
    EXPECT_NE(out.text.find("FrictMat(young=2000000000, poisson=0.2, frictionAngle=radians(35), "
                            "density=2600, label='graincal_grains')"),
              std::string::npos)
        << out.text;
    EXPECT_NE(out.text.find("FrictMat(young=8000000000, poisson=0.2, frictionAngle=radians(35), "
                            "density=2600, label='graincal_walls')"),
              std::string::npos);
    EXPECT_NE(out.text.find("Law2_ScGeom_MindlinPhys_Mindlin()"), std::string::npos);
    EXPECT_NE(out.text.find("blockedDOFs='zXY'"), std::string::npos);
    EXPECT_EQ(out.mediaType, "text/x-python");
    ASSERT_EQ(out.warnings.size(), 1u);
    EXPECT_NE(out.warnings[0].find("increments the tangential force"), std::string::npos);
}

TEST(MaterialExport, ReadsTheRequestAsTheStoreKeepsIt) {
    // Canonical: every target named, null for those not asked.
    json stored = calibration::readCalibrationSpec(request()).canonical;
    stored["targets"].erase("E_MPa");
    stored = calibration::readCalibrationSpec(stored).canonical;
    ASSERT_TRUE(stored["targets"].contains("poisson"));
    for (const MaterialFormat format : {MaterialFormat::yade, MaterialFormat::liggghts}) {
        const MaterialExport out = exportMaterial(7, stored, answer(), format);
        EXPECT_NE(
            out.text.find("# Targets: peak friction 28 deg at a confining stress of 200 kPa."),
            std::string::npos)
            << out.text;
    }
}

// The Hardening Soil targets are named with the others (m's second stress is in the request).
TEST(MaterialExport, NamesTheHardeningSoilTargets) {
    json hardeningSoil = request();
    hardeningSoil["targets"]["E_MPa"] = 18;
    hardeningSoil["targets"]["m"] = 0.4;
    hardeningSoil["targets"]["psi_deg"] = 16;
    hardeningSoil["targets"]["E_oed_MPa"] = 15;
    const MaterialExport out = exportMaterial(7, hardeningSoil, answer(), MaterialFormat::yade);
    EXPECT_NE(out.text.find("# Targets: peak friction 28 deg, E50 18 MPa, dilatancy angle 16 deg, "
                            "E50's stress exponent m 0.4, E_oed^ref 15 MPa at a confining stress "
                            "of 200 kPa."),
              std::string::npos)
        << out.text;
}

TEST(MaterialExport, AnUnsettledAnswerIsExportedWithAWarning) {
    const MaterialExport out =
        exportMaterial(7, request(), answer("infeasible"), MaterialFormat::graincal);
    ASSERT_EQ(out.warnings.size(), 1u);
    EXPECT_NE(out.warnings[0].find("ended infeasible"), std::string::npos);
}

TEST(MaterialExport, TheProfileComesFromTheRequest) {
    json calibrated = request();
    EXPECT_EQ(calibrationProfile(calibrated), "graincal");
    calibrated["numerics"] = {{"profile", "yade"}};
    EXPECT_EQ(calibrationProfile(calibrated), "yade");
    for (const MaterialFormat format :
         {MaterialFormat::graincal, MaterialFormat::yade, MaterialFormat::liggghts}) {
        EXPECT_EQ(parseMaterialFormat(formatName(format)), format);
        EXPECT_EQ(nativeProfile(format), formatName(format));
    }
    EXPECT_EQ(parseMaterialFormat("abaqus"), std::nullopt);
}

TEST(MaterialExport, AYadeProfileCalibrationCarriesOverToYadeAndSaysSoElsewhere) {
    json calibrated = request();
    calibrated["numerics"] = {{"profile", "yade"}};
    calibrated = calibration::readCalibrationSpec(calibrated).canonical;
    const MaterialExport yade = exportMaterial(7, calibrated, answer(), MaterialFormat::yade);
    EXPECT_EQ(yade.profile, "yade");
    EXPECT_TRUE(yade.warnings.empty()) << yade.warnings.front();
    EXPECT_NE(yade.text.find("contact-law profile \"yade\""), std::string::npos) << yade.text;
    // The yade profile clips the attractive normal force as Yade does, with the dashpot that
    // still rebounds at e = 0.4, so Yade's betan is that dashpot's ratio, not the plain
    // -sqrt(5/6) ln e / sqrt(ln^2 e + pi^2) of an unclipped contact.
    char betan[64];
    std::snprintf(betan, sizeof betan, "betan=%.10g,", clippedHertzDampingRatio(0.4));
    EXPECT_NE(yade.text.find(betan), std::string::npos) << betan << "\n" << yade.text;
    const double logE = std::log(0.4);
    char plain[64];
    std::snprintf(plain, sizeof plain, "betan=%.10g,",
                  -std::sqrt(5.0 / 6.0) * logE /
                      std::sqrt(logE * logE + std::numbers::pi * std::numbers::pi));
    EXPECT_EQ(yade.text.find(plain), std::string::npos) << plain << "\n" << yade.text;

    const MaterialExport liggghts =
        exportMaterial(7, calibrated, answer(), MaterialFormat::liggghts);
    ASSERT_FALSE(liggghts.warnings.empty());
    EXPECT_NE(liggghts.warnings[0].find("\"yade\" contact-law profile"), std::string::npos);
    EXPECT_NE(liggghts.warnings[0].find("numerics.profile \"liggghts\""), std::string::npos);
    const MaterialExport graincal =
        exportMaterial(7, calibrated, answer(), MaterialFormat::graincal);
    EXPECT_EQ(json::parse(graincal.text)["numerics"]["profile"], "yade");
}

TEST(MaterialExport, RefusesWhatItCannotExport) {
    EXPECT_THROW(exportMaterial(7, request(), json::object(), MaterialFormat::yade),
                 MaterialExportError);
    json linear = request();
    linear["numerics"] = {{"contact_law", "linear_spring_dashpot"}};
    try {
        exportMaterial(7, linear, answer(), MaterialFormat::liggghts);
        ADD_FAILURE() << "a linear spring-dashpot calibration was exported to LIGGGHTS";
    } catch (const MaterialExportError& error) {
        EXPECT_NE(std::string(error.what()).find("linear_spring_dashpot"), std::string::npos);
    }
    // The graincal spec runs whatever law the calibration used.
    EXPECT_NO_THROW(exportMaterial(7, linear, answer(), MaterialFormat::graincal));
}

}  // namespace
}  // namespace graincal::service
