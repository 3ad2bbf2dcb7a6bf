#include "graincal/contract/curve_columns.hpp"

namespace graincal::contract::detail {

using nlohmann::json;

const std::vector<CurveColumn>& shearCurveColumns() {
    static const std::vector<CurveColumn> columns = {
        {"axial_strain", "", "axial strain e1, compression positive"},
        {"lateral_strain", "", "lateral strain e3"},
        {"volumetric_strain", "", "volumetric strain (< 0: dilation)"},
        {"sigma1_kPa", "kPa", "axial stress"},
        {"sigma3_kPa", "kPa", "lateral stress"},
        {"q_kPa", "kPa", "deviator q = sigma1 - sigma3"},
        {"porosity", "", "porosity"},
        {"coordination_number", "", "contacts per grain"},
        {"unbalanced_force", "", "unbalanced force ratio"},
        {"inertial_number", "",
         "inertial number at the rate the record ran at and the mean stress"},
        {"strain_rate_per_s", "1/s",
         "the axial strain rate the strain since the previous record ran at (its mean)"},
        {"kinetic_elastic_ratio", "",
         "the grains' kinetic energy over the contacts' elastic energy"},
        {"non_affine_kinetic_elastic_ratio", "",
         "the same without the kinetic energy of the best-fitting homogeneous velocity field: what "
         "the rate control watches"},
    };
    return columns;
}

const std::vector<CurveColumn>& oedometerCurveColumns() {
    static const std::vector<CurveColumn> columns = {
        {"goal_kPa", "kPa", "the stage's vertical stress goal"},
        {"stress_kPa", "kPa", "the vertical stress reached"},
        {"strain", "", "vertical strain"},
        {"void_ratio", "", "void ratio of the grains' volume"},
        {"void_ratio_from_strain", "", "void ratio from the initial one and the vertical strain"},
        {"lateral_stress_kPa", "kPa", "lateral stress on the side walls"},
        {"K0", "", "lateral over vertical stress"},
        {"porosity", "", "porosity"},
        {"coordination_number", "", "contacts per grain"},
        {"mechanical_coordination_number", "", "contacts per grain with two or more contacts"},
        {"mean_overlap_ratio", "", "mean overlap over the radius"},
        {"unbalanced_force", "", "unbalanced force ratio"},
        {"steps", "", "DEM steps of the stage", true},
    };
    return columns;
}

json curveColumnsComponent() {
    json names = json::object(), units = json::object();
    for (const auto& [test, columns] : {std::pair{"shear", &shearCurveColumns()},
                                        std::pair{"oedometer", &oedometerCurveColumns()}}) {
        names[test] = json::array();
        units[test] = json::object();
        for (const auto& column : *columns) {
            names[test].push_back(column.name);
            units[test][column.name] = column.unit;
        }
    }
    return {{"description",
             "The columns of the curves' CSV files, in order: a shear stage's curve (one row per "
             "record) and an oedometer's stages (one row per stage); x-units gives each unit "
             "(\"\" for a ratio or a count)."},
            {"x-columns", names},
            {"x-units", units}};
}

}  // namespace graincal::contract::detail
