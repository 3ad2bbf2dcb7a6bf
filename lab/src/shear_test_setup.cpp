#include "graincal/lab/shear_test_setup.hpp"

#include "graincal/lab/lab_spec.hpp"
#include "graincal/lab/packing_source.hpp"

namespace graincal::lab {

ShearTestSetup shearTestSetup(const nlohmann::json& spec, const LabHooks& hooks) {
    const detail::LabPlan plan = detail::readLabSpec(spec);
    if (plan.test != "biaxial" && plan.test != "triaxial")
        throw contract::SpecError(
            "/test",
            "a shear test (biaxial or triaxial) has a shear setup, not \"" + plan.test + "\"");
    ShearTestSetup setup;
    setup.mode = plan.mode;
    // Generated without a run control, as a packing outside a run is: nothing to cancel or report.
    setup.packing = detail::obtainPacking(plan, hooks, {}, setup.packingSource);
    setup.conditions = plan.shear.conditions;
    return setup;
}

}  // namespace graincal::lab
