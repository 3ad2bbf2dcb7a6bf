#include "graincal/lab/packing_source.hpp"

#include "graincal/store/store.hpp"

#include <fstream>
#include <sstream>

namespace graincal::lab::detail {

lab::Packing obtainPacking(const LabPlan& plan, const LabHooks& hooks,
                           const lab::RunControl& generation, std::string& source) {
    if (plan.packingFile) {
        std::ifstream in(*plan.packingFile);
        if (!in) throw lab::LabError("cannot open the packing file " + *plan.packingFile);
        source = "file " + *plan.packingFile;
        return lab::readPackingText(in, plan.mode);
    }
    const std::string specJson = plan.packingKey.dump();
    const std::string key = db::hashSpec(specJson);
    if (hooks.loadPacking) {
        const std::string text = hooks.loadPacking(key);
        if (!text.empty()) {
            std::istringstream in(text);
            source = "cache " + key;
            return lab::readPackingText(in, plan.mode);
        }
    }
    lab::PackingSpec spec = plan.packing;
    const std::string relation = db::hashSpec(plan.relationKey.dump());
    if (!spec.generationFriction && hooks.loadGenerationTrials)
        spec.learned = hooks.loadGenerationTrials(relation);
    auto learn = [&](const std::vector<lab::GenerationTrial>& trials) {
        if (hooks.storeGenerationTrials)
            hooks.storeGenerationTrials(relation, spec.seed, spec.porosity, trials);
    };
    lab::Packing packing;
    try {
        packing = lab::generatePacking(spec, generation);
    } catch (const lab::PorosityOutOfRange& refused) {
        learn(refused.trials);  // where this grading's range lies is worth knowing too
        throw;
    }
    learn(packing.trials);
    source = "generated " + key;
    if (hooks.storePacking) {
        std::ostringstream out;
        lab::writePackingText(out, packing);
        hooks.storePacking({key, specJson, out.str(), packing.size(), packing.porosity,
                            packing.coordinationNumber});
    }
    return packing;
}

}  // namespace graincal::lab::detail
