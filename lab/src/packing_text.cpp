#include "graincal/lab/packing.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <istream>
#include <limits>
#include <numbers>
#include <optional>
#include <ostream>
#include <sstream>

namespace graincal::lab {

Packing readPackingText(std::istream& in, Mode mode) {
    std::vector<std::array<double, 4>> rows;
    std::optional<Box> storedBox;  // graincal's own files say where their walls stood
    double coordination = 0.0, stress = 0.0;
    Packing generation;  // how graincal made it, when its own file says
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (line.rfind("# box lower ", 0) == 0) {
            std::istringstream words(line.substr(12));
            Box box;
            std::string upperWord;
            if (words >> box.lower[0] >> box.lower[1] >> box.lower[2] >> upperWord >>
                    box.upper[0] >> box.upper[1] >> box.upper[2] &&
                upperWord == "upper")
                storedBox = box;
        }
        if (line.rfind("# state coordination ", 0) == 0) {
            std::istringstream words(line.substr(21));
            std::string stressWord;
            words >> coordination >> stressWord >> stress;
        }
        if (line.rfind("# generation target ", 0) == 0) {
            std::istringstream words(line.substr(20));
            std::string toleranceWord, frictionWord, searchedWord;
            double target, tolerance, friction;
            int searched;
            if (words >> target >> toleranceWord >> tolerance >> frictionWord >> friction >>
                    searchedWord >> searched &&
                toleranceWord == "tolerance" && frictionWord == "friction_deg" &&
                searchedWord == "searched") {
                generation.targetPorosity = target;
                generation.porosityTolerance = tolerance;
                generation.generationFriction = friction * std::numbers::pi / 180;
                generation.frictionSearched = searched != 0;
            }
        }
        if (line.rfind("# generation relative_density ", 0) == 0) {
            std::istringstream words(line.substr(30));
            double dr;
            if (words >> dr) generation.targetRelativeDensity = dr;
        }
        if (line.rfind("# generation trials", 0) == 0 && line.find(')') != std::string::npos) {
            std::istringstream words(line.substr(line.find(')') + 1));
            double friction, porosity;
            while (words >> friction >> porosity)
                generation.trials.push_back({friction * std::numbers::pi / 180, porosity});
        }
        const auto hash = line.find('#');
        if (hash != std::string::npos) line.erase(hash);
        std::istringstream fields(line);
        std::array<double, 4> row{};
        int count = 0;
        double value;
        while (count < 4 && fields >> value)
            row[count++] = value;
        if (count == 0 && fields.eof()) continue;
        if (count < 4 ||
            !std::all_of(row.begin(), row.end(), [](double v) { return std::isfinite(v); }))
            throw LabError("packing file line " + std::to_string(number) +
                           ": expected four numbers \"x y z r\"");
        if (!(row[3] > 0))
            throw LabError("packing file line " + std::to_string(number) +
                           ": the radius must be positive");
        rows.push_back(row);
    }
    if (rows.size() < 2) throw LabError("the packing file holds fewer than two grains");

    // Plane strain: the coordinate with (almost) no spread is the out-of-plane axis.
    std::array<int, 3> axes{0, 1, 2};
    if (mode == Mode::PlaneStrain) {
        std::array<double, 3> spread{};
        double largest = 0;
        for (int a = 0; a < 3; ++a) {
            double lo = std::numeric_limits<double>::infinity(), hi = -lo;
            for (const auto& r : rows) {
                lo = std::min(lo, r[a]);
                hi = std::max(hi, r[a]);
            }
            spread[a] = hi - lo;
            largest = std::max(largest, spread[a]);
        }
        const int flat = int(std::min_element(spread.begin(), spread.end()) - spread.begin());
        if (spread[flat] > 1e-9 * largest)
            throw LabError("the packing file is not plane: no coordinate is constant");
        int k = 0;
        for (int a = 0; a < 3; ++a)
            if (a != flat) axes[k++] = a;
        axes[2] = flat;
    }

    Packing packing;
    packing.mode = mode;
    const int dim = mode == Mode::PlaneStrain ? 2 : 3;
    for (int a = 0; a < dim; ++a) {
        packing.box.lower[a] = std::numeric_limits<double>::infinity();
        packing.box.upper[a] = -std::numeric_limits<double>::infinity();
    }
    for (const auto& r : rows) {
        std::array<double, 3> c{0, 0, 0};
        for (int a = 0; a < dim; ++a) {
            c[a] = r[axes[a]];
            packing.box.lower[a] = std::min(packing.box.lower[a], c[a] - r[3]);
            packing.box.upper[a] = std::max(packing.box.upper[a], c[a] + r[3]);
        }
        packing.centres.push_back(c);
        packing.radii.push_back(r[3]);
    }
    // A packing made under stress (Yade's at 10 kPa, graincal's at its generation stress) presses
    // on its walls: walls at the grains' bounding box would unload it before the test, and the
    // reloaded sample is stiffer (E50 x1.5 on Yade's triax3d.py packings). The file's box, in the
    // file's coordinates, puts them back where they stood.
    if (storedBox) {
        for (int a = 0; a < dim; ++a) {
            const double lower = storedBox->lower[axes[a]], upper = storedBox->upper[axes[a]];
            if (!(lower < upper))
                throw LabError("the packing file's box is empty along its axis " +
                               std::to_string(axes[a]) + ": lower " + std::to_string(lower) +
                               " m, upper " + std::to_string(upper) + " m");
            for (std::size_t i = 0; i < packing.size(); ++i)
                if (packing.centres[i][a] < lower || packing.centres[i][a] > upper)
                    throw LabError("grain " + std::to_string(i + 1) +
                                   " of the packing file lies outside its box (axis " +
                                   std::to_string(axes[a]) + ", " +
                                   std::to_string(packing.centres[i][a]) + " m outside [" +
                                   std::to_string(lower) + ", " + std::to_string(upper) + "] m)");
            packing.box.lower[a] = lower;
            packing.box.upper[a] = upper;
        }
    }
    packing.coordinationNumber = coordination;
    packing.stressPa = stress;
    packing.targetPorosity = generation.targetPorosity;
    packing.porosityTolerance = generation.porosityTolerance;
    packing.generationFriction = generation.generationFriction;
    packing.frictionSearched = generation.frictionSearched;
    packing.trials = std::move(generation.trials);
    packing.targetRelativeDensity = generation.targetRelativeDensity;
    setRangeFromTrials(packing);
    double solid = 0, box = 1;
    for (const double r : packing.radii)
        solid += dim == 2 ? std::numbers::pi * r * r : 4.0 / 3.0 * std::numbers::pi * r * r * r;
    for (int a = 0; a < dim; ++a)
        box *= packing.box.extent(a);
    packing.porosity = 1.0 - solid / box;
    return packing;
}

void writePackingText(std::ostream& out, const Packing& packing) {
    out << std::setprecision(17);
    out << "# graincal packing: " << packing.size() << " grains, "
        << (packing.mode == Mode::PlaneStrain ? "plane strain (z constant)" : "3D") << ", porosity "
        << packing.porosity << "\n";
    out << "# box lower " << packing.box.lower[0] << " " << packing.box.lower[1] << " "
        << packing.box.lower[2] << " upper " << packing.box.upper[0] << " " << packing.box.upper[1]
        << " " << packing.box.upper[2] << "\n";
    out << "# state coordination " << packing.coordinationNumber << " stress_Pa "
        << packing.stressPa << "\n";
    if (std::isfinite(packing.targetPorosity)) {
        out << "# generation target " << packing.targetPorosity << " tolerance "
            << packing.porosityTolerance << " friction_deg "
            << packing.generationFriction * 180 / std::numbers::pi << " searched "
            << (packing.frictionSearched ? 1 : 0) << "\n";
        if (std::isfinite(packing.targetRelativeDensity))
            out << "# generation relative_density " << packing.targetRelativeDensity << "\n";
        out << "# generation trials (friction_deg porosity)";
        for (const auto& t : packing.trials)
            out << " " << t.friction * 180 / std::numbers::pi << " " << t.porosity;
        out << "\n";
    }
    out << "# x y z r (m)\n";
    for (std::size_t i = 0; i < packing.size(); ++i)
        out << packing.centres[i][0] << " " << packing.centres[i][1] << " " << packing.centres[i][2]
            << " " << packing.radii[i] << "\n";
}

}  // namespace graincal::lab
