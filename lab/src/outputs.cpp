#include "graincal/lab/outputs.hpp"

#include "graincal/contract/curve_columns.hpp"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace graincal::lab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::ofstream openFor(const fs::path& file) {
    std::ofstream out(file);
    if (!out) throw std::runtime_error("cannot write " + file.string());
    out << std::setprecision(10);
    return out;
}

/// Columns of equal length from an object of arrays, in the given order.
void writeColumns(const fs::path& file, const json& columns,
                  const std::vector<std::string>& order) {
    auto out = openFor(file);
    std::size_t rows = 0;
    for (std::size_t c = 0; c < order.size(); ++c) {
        out << (c ? "," : "") << order[c];
        rows = std::max(rows, columns.at(order[c]).size());
    }
    out << "\n";
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t c = 0; c < order.size(); ++c) {
            const auto& column = columns.at(order[c]);
            out << (c ? "," : "");
            if (r < column.size() && column[r].is_number()) out << column[r].get<double>();
        }
        out << "\n";
    }
}

std::vector<std::string> columnNames(const std::vector<contract::detail::CurveColumn>& columns) {
    std::vector<std::string> names;
    for (const auto& column : columns)
        names.push_back(column.name);
    return names;
}

std::string stressTag(double kPa) {
    std::ostringstream tag;
    tag << kPa;
    return tag.str();
}

}  // namespace

std::vector<fs::path> writeCurvesCsv(const json& result, const fs::path& directory) {
    fs::create_directories(directory);
    std::vector<fs::path> written;
    const std::string test = result.value("test", "");
    if (!result.contains("stages")) return written;
    if (test == "oedometer") {
        const auto order = columnNames(contract::detail::oedometerCurveColumns());
        json columns = json::object();
        for (const auto& name : order)
            columns[name] = json::array();
        for (const auto& stage : result["stages"])
            for (const auto& name : order)
                columns[name].push_back(stage.value(name, json()));
        written.push_back(directory / "oedometer.csv");
        writeColumns(written.back(), columns, order);
    } else {
        const auto order = columnNames(contract::detail::shearCurveColumns());
        for (const auto& stage : result["stages"]) {
            written.push_back(directory /
                              (test + "_" + stressTag(stage["confining_kPa"]) + "kPa.csv"));
            writeColumns(written.back(), stage["curve"], order);
        }
    }
    return written;
}

std::vector<fs::path> writeVtkSnapshot(const lab::Snapshot& snapshot, const fs::path& directory) {
    fs::create_directories(directory);
    const fs::path grains = directory / (snapshot.label + "_grains.vtk");
    {
        auto out = openFor(grains);
        const std::size_t n = snapshot.positions.size();
        out << "# vtk DataFile Version 3.0\n"
            << "graincal grains " << snapshot.label << " t=" << snapshot.time << " s\n"
            << "ASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
        for (const auto& x : snapshot.positions)
            out << x[0] << " " << x[1] << " " << x[2] << "\n";
        out << "VERTICES " << n << " " << 2 * n << "\n";
        for (std::size_t i = 0; i < n; ++i)
            out << "1 " << i << "\n";
        out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
        for (const double r : snapshot.radii)
            out << r << "\n";
        out << "VECTORS velocity double\n";
        for (const auto& v : snapshot.velocities)
            out << v[0] << " " << v[1] << " " << v[2] << "\n";
    }
    const fs::path contacts = directory / (snapshot.label + "_contacts.vtk");
    {
        auto out = openFor(contacts);
        const std::size_t m = snapshot.contacts.size();
        // Each contact is a line from the first grain's centre to the contact point.
        out << "# vtk DataFile Version 3.0\n"
            << "graincal contact forces " << snapshot.label << "\n"
            << "ASCII\nDATASET POLYDATA\nPOINTS " << 2 * m << " double\n";
        for (const auto& c : snapshot.contacts) {
            const auto& a = snapshot.positions[c.first];
            out << a[0] << " " << a[1] << " " << a[2] << "\n"
                << c.point[0] << " " << c.point[1] << " " << c.point[2] << "\n";
        }
        out << "LINES " << m << " " << 3 * m << "\n";
        for (std::size_t k = 0; k < m; ++k)
            out << "2 " << 2 * k << " " << 2 * k + 1 << "\n";
        out << "CELL_DATA " << m << "\nVECTORS force double\n";
        for (const auto& c : snapshot.contacts)
            out << c.force[0] << " " << c.force[1] << " " << c.force[2] << "\n";
        out << "SCALARS force_magnitude double 1\nLOOKUP_TABLE default\n";
        for (const auto& c : snapshot.contacts)
            out << std::sqrt(c.force[0] * c.force[0] + c.force[1] * c.force[1] +
                             c.force[2] * c.force[2])
                << "\n";
        out << "SCALARS wall_contact int 1\nLOOKUP_TABLE default\n";
        for (const auto& c : snapshot.contacts)
            out << (c.wall ? 1 : 0) << "\n";
    }
    return {grains, contacts};
}

}  // namespace graincal::lab
