// Packings: generated to the target porosity with the grading kept, reproducible from the seed,
// and exchanged as Yade's "x y z r" text.
#include "graincal/lab/packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <sstream>
#include <vector>

namespace graincal::lab {
namespace {

PackingSpec smallSpec(double porosity = 0.19) {
    PackingSpec spec;
    spec.width = 0.015;
    spec.height = 0.03;
    spec.porosity = porosity;
    return spec;
}

/// The smallest sample the spec allows (four of the largest grains across): ~130 grains, whose
/// random packings range over porosities of about 0.19 to 0.22.
PackingSpec tinySpec(double porosity) {
    PackingSpec spec;
    spec.width = 0.010;
    spec.height = 0.020;
    spec.porosity = porosity;
    return spec;
}

double porosityFrom(const Packing& p) {
    double solid = 0;
    for (const double r : p.radii)
        solid += std::numbers::pi * r * r;
    return 1 - solid / (p.box.extent(0) * p.box.extent(1));
}

TEST(Packing, ReachesTheTargetPorosityWithGrainsOfTheSieveSizes) {
    const auto packing = generatePacking(smallSpec());
    EXPECT_NEAR(packing.porosity, 0.19, 0.003);
    EXPECT_NEAR(porosityFrom(packing), packing.porosity, 1e-9);  // the walls' box, not a claim
    EXPECT_GT(packing.size(), 200u);
    // Jammed, not a loose gas (whose coordination is ~0); frictional disks hold with fewer
    // contacts than the frictionless 4.
    EXPECT_GT(packing.coordinationNumber, 2.5);
    EXPECT_NEAR(packing.stressPa, 1e3, 0.05e3);
    const auto grading = Grading::study();
    for (const double r : packing.radii) {
        double nearest = 1;
        for (const double d : grading.diameters)
            nearest = std::min(nearest, std::abs(2 * r / d - 1));
        EXPECT_LT(nearest, 2e-3) << "a grain of " << 2 * r * 1e3 << " mm";
    }
}

TEST(Packing, MeetsFourPorositiesAcrossItsRangeWithinTheTolerance) {
    // Each search starts from what the earlier ones learned, as the store makes it do.
    std::vector<GenerationTrial> learned;
    std::vector<double> found;
    for (const double target : {0.195, 0.200, 0.205, 0.210}) {
        auto spec = tinySpec(target);
        spec.learned = learned;
        const auto packing = generatePacking(spec);
        EXPECT_NEAR(porosityFrom(packing), target, 0.003) << "target " << target;
        EXPECT_DOUBLE_EQ(packing.targetPorosity, target);
        EXPECT_DOUBLE_EQ(packing.porosityTolerance, 0.003);
        EXPECT_TRUE(packing.frictionSearched);
        ASSERT_FALSE(packing.trials.empty());
        EXPECT_DOUBLE_EQ(packing.trials.back().friction, packing.generationFriction);
        EXPECT_DOUBLE_EQ(packing.trials.back().porosity, packing.porosity);
        EXPECT_GE(packing.generationFriction, 0.0);
        EXPECT_LE(packing.generationFriction, loosestFriction());
        found.push_back(packing.generationFriction);
        learned.insert(learned.end(), packing.trials.begin(), packing.trials.end());
    }
    // Looser takes rougher grains (across the range; neighbours may be within the noise).
    EXPECT_LT(found.front(), found.back());
}

TEST(Packing, RefusesATargetOutsideItsRangeNamingTheRangeAsMeasured) {
    for (const double target : {0.15, 0.27}) {
        // The range's ends made on their own, with the friction fixed at each end (the grains
        // are those of this target: their number follows from it).
        auto end = [target](double friction) {
            auto spec = tinySpec(target);
            spec.generationFriction = friction;
            spec.porosityTolerance = 0.1;
            return generatePacking(spec).porosity;
        };
        const double dense = end(0.0), loose = end(loosestFriction());
        ASSERT_LT(dense + 0.01, loose);
        try {
            generatePacking(tinySpec(target));
            ADD_FAILURE() << "a porosity of " << target << " was reached";
        } catch (const PorosityOutOfRange& e) {
            EXPECT_DOUBLE_EQ(e.target, target);
            EXPECT_LE(e.densest, dense);  // the lowest of the trials, the end among them
            EXPECT_GE(e.loosest, loose);
            const std::string why = e.what();
            EXPECT_NE(why.find("porosity_out_of_range"), std::string::npos) << why;
            std::ostringstream range;
            range.setf(std::ios::fixed);
            range.precision(4);
            range << e.densest << " to " << e.loosest;
            EXPECT_NE(why.find(range.str()), std::string::npos) << why;
            EXPECT_NE(why.find(target < 0.2 ? "denser" : "looser"), std::string::npos) << why;
        }
    }
}

TEST(Packing, AFixedGenerationFrictionIsKeptAndFailsOutsideTheTolerance) {
    auto spec = tinySpec(0.21);
    spec.generationFriction = 0.0;  // the densest state, far from 0.21
    try {
        generatePacking(spec);
        ADD_FAILURE();
    } catch (const LabError& e) {
        EXPECT_NE(std::string(e.what()).find("generation_friction_deg"), std::string::npos)
            << e.what();
    }
}

TEST(RelativeDensity, IsAstmsIndexOnVoidRatios) {
    // n 0.16 and 0.20: e_min = 0.16/0.84 = 0.190476, e_max = 0.25. At n = 0.18, e = 0.219512 and
    // D_r = (0.25 − 0.219512) / (0.25 − 0.190476) = 0.512195; linear in porosity it would be 0.5.
    EXPECT_NEAR(relativeDensityOf(0.18, 0.16, 0.20), (0.25 - 0.18 / 0.82) / (0.25 - 0.16 / 0.84),
                1e-12);
    EXPECT_NEAR(relativeDensityOf(0.18, 0.16, 0.20), 0.512195, 1e-6);
    EXPECT_DOUBLE_EQ(relativeDensityOf(0.16, 0.16, 0.20), 1.0);
    EXPECT_DOUBLE_EQ(relativeDensityOf(0.20, 0.16, 0.20), 0.0);
    for (const double dr : {0.0, 0.3, 0.9, 1.0})
        EXPECT_NEAR(relativeDensityOf(porosityAtRelativeDensity(dr, 0.16, 0.20), 0.16, 0.20), dr,
                    1e-12);
    EXPECT_TRUE(std::isnan(relativeDensityOf(0.18, 0.2, 0.2)));
}

TEST(RelativeDensity, EachSeedPacksWhereItsOwnRangeSays) {
    // The ends are measured on the seed's own grains, so that D_r 1 is its densest state and
    // D_r 0 its loosest; between them the porosity falls as D_r rises.
    for (const std::uint64_t seed : {1u, 2u}) {
        std::map<double, Packing> made;
        for (const double dr :
             seed == 1 ? std::vector<double>{0.0, 0.5, 1.0} : std::vector<double>{0.5}) {
            PackingSpec spec = smallSpec();
            spec.seed = seed;
            spec.relativeDensity = dr;
            spec.porosity = 0.5;  // ignored: the relative density is the target
            const Packing p = generatePacking(spec);
            ASSERT_TRUE(std::isfinite(p.densestPorosity) && std::isfinite(p.loosestPorosity));
            EXPECT_LT(p.densestPorosity + 0.02, p.loosestPorosity) << "a range to place D_r in";
            const double target =
                porosityAtRelativeDensity(dr, p.densestPorosity, p.loosestPorosity);
            EXPECT_NEAR(p.targetPorosity, target, 1e-12);
            EXPECT_LE(std::abs(p.porosity - target), spec.porosityTolerance);
            EXPECT_NEAR(porosityFrom(p), p.porosity, 1e-12);
            EXPECT_EQ(p.targetRelativeDensity, dr);
            // The first two trials are the ends, at no friction and the loosest friction.
            ASSERT_GE(p.trials.size(), 2u);
            EXPECT_EQ(p.trials[0].friction, 0.0);
            EXPECT_EQ(p.trials[1].friction, loosestFriction());
            made.emplace(dr, p);
        }
        if (seed == 1) {
            EXPECT_EQ(made.at(1.0).generationFriction, 0.0);
            EXPECT_EQ(made.at(0.0).generationFriction, loosestFriction());
            EXPECT_GT(made.at(0.0).porosity, made.at(0.5).porosity);
            EXPECT_GT(made.at(0.5).porosity, made.at(1.0).porosity);
        }
        // A packing read back from its text reports the range it was made in.
        std::stringstream text;
        writePackingText(text, made.at(0.5));
        const Packing back = readPackingText(text, Mode::PlaneStrain);
        EXPECT_EQ(back.densestPorosity, made.at(0.5).densestPorosity);
        EXPECT_EQ(back.loosestPorosity, made.at(0.5).loosestPorosity);
        EXPECT_EQ(back.targetRelativeDensity, 0.5);
    }
}

TEST(Grading, DrawnGrainsFollowTheCurveByMass) {
    // Mass fraction of each sieve size (sphere mass ∝ d³) against the steps of the curve, over
    // many draws.
    const auto grading = Grading::study();
    GradingSampler sampler(grading, 3);
    std::map<int, double> massBySize;
    double total = 0;
    for (int k = 0; k < 200000; ++k) {
        const double d = sampler.next();
        massBySize[int(std::lround(d * 1e4))] += d * d * d;
        total += d * d * d;
    }
    for (std::size_t k = 0; k < grading.diameters.size(); ++k) {
        const double expected =
            grading.passingFraction[k] - (k ? grading.passingFraction[k - 1] : 0.0);
        const double measured = massBySize[int(std::lround(grading.diameters[k] * 1e4))] / total;
        EXPECT_NEAR(measured, expected, 0.01) << "size " << grading.diameters[k] * 1e3 << " mm";
    }
    // Continuous reading: the mass passing each sieve matches the curve.
    Grading continuous = grading;
    continuous.kind = GradingKind::Continuous;
    GradingSampler spread(continuous, 4);
    std::vector<double> passing(grading.diameters.size(), 0.0);
    total = 0;
    for (int k = 0; k < 200000; ++k) {
        const double d = spread.next();
        for (std::size_t s = 0; s < grading.diameters.size(); ++s)
            if (d <= grading.diameters[s] * (1 + 1e-12)) passing[s] += d * d * d;
        total += d * d * d;
    }
    for (std::size_t s = 1; s < grading.diameters.size(); ++s)
        EXPECT_NEAR(passing[s] / total, grading.passingFraction[s] - grading.passingFraction[0],
                    0.01)
            << "sieve " << grading.diameters[s] * 1e3 << " mm";
}

TEST(Packing, SameSeedGivesTheSamePackingAndAnotherSeedAnother) {
    const auto a = generatePacking(tinySpec(0.205)), b = generatePacking(tinySpec(0.205));
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(a.generationFriction, b.generationFriction);
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(a.centres[i], b.centres[i]);
    auto other = tinySpec(0.205);
    other.seed = 2;
    const auto c = generatePacking(other);
    EXPECT_NE(a.centres.front(), c.centres.front());
    // What the search found reproduces the packing without a search.
    auto fixed = tinySpec(0.205);
    fixed.generationFriction = a.generationFriction;
    const auto d = generatePacking(fixed);
    ASSERT_EQ(d.size(), a.size());
    for (std::size_t i = 0; i < a.size(); ++i)
        EXPECT_EQ(d.centres[i], a.centres[i]);
    EXPECT_FALSE(d.frictionSearched);
}

TEST(Packing, StudySizedSampleHoldsAboutThe3200GrainsOfTheStudy) {
    // The count follows from the grading and the porosity alone (no simulation needed to check
    // it): the study's Yade factory made exactly 3200 at n = 0.162.
    GradingSampler sampler(Grading::study(), 1);
    double area = 0;
    int count = 0;
    while (area < (1 - 0.16) * 0.05 * 0.10) {
        const double d = sampler.next();
        area += std::numbers::pi * d * d / 4;
        ++count;
    }
    EXPECT_NEAR(count, 3200, 150);
}

TEST(PackingText, RoundTripsAndReadsYadeFilesWithTheOutOfPlaneAxisFirst) {
    const auto packing = generatePacking(tinySpec(0.2));
    std::stringstream text;
    writePackingText(text, packing);
    const auto back = readPackingText(text, Mode::PlaneStrain);
    ASSERT_EQ(back.size(), packing.size());
    EXPECT_DOUBLE_EQ(back.radii[7], packing.radii[7]);
    EXPECT_DOUBLE_EQ(back.centres[7][1], packing.centres[7][1]);
    EXPECT_DOUBLE_EQ(back.box.upper[1], packing.box.upper[1]);
    EXPECT_NEAR(back.porosity, packing.porosity, 1e-12);
    EXPECT_DOUBLE_EQ(back.targetPorosity, packing.targetPorosity);
    EXPECT_NEAR(back.generationFriction, packing.generationFriction, 1e-12);
    EXPECT_EQ(back.frictionSearched, packing.frictionSearched);
    ASSERT_EQ(back.trials.size(), packing.trials.size());
    EXPECT_NEAR(back.trials.back().porosity, packing.trials.back().porosity, 1e-12);

    // The study's scripts: x is out of plane (blockedDOFs 'xYZ'), y horizontal, z vertical.
    std::stringstream yade(
        "# exported by yade\n0 0.001 0.002 0.0005\n0 0.003 0.0021 0.0006 # c\n"
        "\n0 0.002 0.004 0.0004\n");
    const auto imported = readPackingText(yade, Mode::PlaneStrain);
    ASSERT_EQ(imported.size(), 3u);
    EXPECT_DOUBLE_EQ(imported.centres[1][0], 0.003);
    EXPECT_DOUBLE_EQ(imported.centres[1][1], 0.0021);
    EXPECT_DOUBLE_EQ(imported.box.lower[0], 0.0005);  // walls at the grains' bounding box
    EXPECT_DOUBLE_EQ(imported.box.upper[1], 0.0044);
}

// A packing made under stress presses on its walls: the file's box puts them back where they
// stood (in the file's coordinates, whichever axis is out of plane), instead of at the grains'
// bounding box, which would unload the sample before its test.
TEST(PackingText, TheFilesBoxPlacesTheWallsWhereTheyStood) {
    std::stringstream yade(
        "# box lower -1 0.0006 0.0012 upper 1 0.0042 0.0047\n"
        "0 0.001 0.002 0.0005\n0 0.003 0.0021 0.0006\n0 0.002 0.004 0.0004\n");
    const auto plane = readPackingText(yade, Mode::PlaneStrain);
    EXPECT_DOUBLE_EQ(plane.box.lower[0], 0.0006);  // file y, inside the grains' 0.0005
    EXPECT_DOUBLE_EQ(plane.box.upper[0], 0.0042);  // inside 0.0036 + 0.0006
    EXPECT_DOUBLE_EQ(plane.box.lower[1], 0.0012);
    EXPECT_DOUBLE_EQ(plane.box.upper[1], 0.0047);
    const double solid = std::numbers::pi * (0.0005 * 0.0005 + 0.0006 * 0.0006 + 0.0004 * 0.0004);
    EXPECT_NEAR(plane.porosity, 1 - solid / (0.0036 * 0.0035), 1e-12);

    std::stringstream grains3d(
        "# box lower 0 0 0 upper 0.004 0.004 0.005\n0.001 0.001 0.001 0.0011\n"
        "0.003 0.003 0.004 0.0012\n");
    const auto box = readPackingText(grains3d, Mode::ThreeD).box;
    EXPECT_DOUBLE_EQ(box.upper[2], 0.005);
    EXPECT_DOUBLE_EQ(box.lower[0], 0.0);

    std::stringstream outside(
        "# box lower 0 0 0 upper 0.004 0.004 0.0035\n"
        "0.001 0.001 0.001 0.001\n0.003 0.003 0.004 0.001\n");
    try {
        readPackingText(outside, Mode::ThreeD);
        ADD_FAILURE() << "a grain outside the box was read";
    } catch (const LabError& e) {
        EXPECT_NE(std::string(e.what()).find("grain 2"), std::string::npos) << e.what();
    }
}

TEST(PackingText, BadRowsAreRefusedWithTheLineNumber) {
    std::stringstream bad("0 0 0 0.001\n0 1 2\n");
    try {
        readPackingText(bad, Mode::ThreeD);
        ADD_FAILURE();
    } catch (const LabError& e) {
        EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
    }
    std::stringstream notPlane("0 0 0 0.001\n1 1 1 0.001\n");
    EXPECT_THROW(readPackingText(notPlane, Mode::PlaneStrain), LabError);
}

TEST(Grading, BadCurvesAreRefusedNamingTheField) {
    Grading g = Grading::study();
    g.passingFraction.back() = 0.9;
    try {
        g.validate();
        ADD_FAILURE();
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.field(), "grading.passing_percent");
    }
    g = Grading::study();
    std::swap(g.diameters[1], g.diameters[2]);
    try {
        g.validate();
        ADD_FAILURE();
    } catch (const InvalidParameter& e) {
        EXPECT_EQ(e.field(), "grading.diameters_mm");
    }
}

}  // namespace
}  // namespace graincal::lab
