#include "graincal/bench/figure_table.hpp"

#include <iomanip>

namespace graincal::bench {

void printFigureTable(std::ostream& out, const nlohmann::json& figures) {
    for (const auto& [name, value] : figures.items()) {
        if (!value.is_object()) {
            out << name << ": " << value << "\n";
            continue;
        }
        out << name << "\n";
        for (const auto& [key, figure] : value.items())
            out << "  " << std::left << std::setw(28) << key << " " << figure << "\n";
    }
}

}  // namespace graincal::bench
