#include "scripted_run_backend.hpp"

#include <chrono>
#include <filesystem>
#include <stdexcept>
#include <thread>

namespace graincal::service::testing {
namespace {

using nlohmann::json;

std::int64_t integerField(const json& spec, const char* name, std::int64_t fallback,
                          std::int64_t minimum, std::int64_t maximum) {
    if (!spec.contains(name)) return fallback;
    const json& value = spec.at(name);
    const std::string pointer = std::string("/") + name;
    if (!value.is_number_integer()) throw contract::SpecError(pointer, "must be an integer");
    const std::int64_t number = value.get<std::int64_t>();
    if (number < minimum || number > maximum) {
        throw contract::SpecError(
            pointer, "must be " + std::to_string(minimum) + " to " + std::to_string(maximum));
    }
    return number;
}

std::string textField(const json& spec, const char* name, const std::string& fallback) {
    if (!spec.contains(name)) return fallback;
    if (!spec.at(name).is_string()) {
        throw contract::SpecError(std::string("/") + name, "must be a string");
    }
    return spec.at(name).get<std::string>();
}

json canonicalTestSpec(const json& spec) {
    if (!spec.is_object()) throw contract::SpecError("", "a lab spec is a JSON object");
    for (const auto& [name, value] : spec.items()) {
        if (name != "test" && name != "steps" && name != "step_ms" && name != "outcome" &&
            name != "label" && name != "packing_key" && name != "hold_until_file" &&
            name != "sample") {
            throw contract::SpecError("/" + name, "unknown field");
        }
    }
    if (!spec.contains("test")) throw contract::SpecError("/test", "is required");
    const std::string test = textField(spec, "test", "");
    if (test != "packing" && test != "oedometer" && test != "biaxial" && test != "triaxial") {
        throw contract::SpecError("/test", "must be packing, oedometer, biaxial or triaxial");
    }
    const std::string outcome = textField(spec, "outcome", "ok");
    if (outcome != "ok" && outcome != "fail" && outcome != "throw") {
        throw contract::SpecError("/outcome", "must be ok, fail or throw");
    }
    json canonical = {{"test", test},
                      {"steps", integerField(spec, "steps", 5, 1, 10000)},
                      {"step_ms", integerField(spec, "step_ms", 1, 0, 60000)},
                      {"outcome", outcome},
                      {"label", textField(spec, "label", "")},
                      {"packing_key", textField(spec, "packing_key", "")}};
    if (spec.contains("sample")) {  // only a packing file, as the lab spec's
        const json& sample = spec.at("sample");
        if (!sample.is_object() || sample.size() != 1 || !sample.contains("packing_file") ||
            !sample.at("packing_file").is_string())
            throw contract::SpecError("/sample", "holds only a packing_file here");
        canonical["sample"] = sample;
    }
    if (spec.contains("hold_until_file")) {
        const std::string path = textField(spec, "hold_until_file", "");
        if (path.empty()) throw contract::SpecError("/hold_until_file", "must not be empty");
        canonical["hold_until_file"] = path;
    }
    return canonical;
}

// False when the run was cancelled while it waited.
bool holdUntilFileExists(const json& spec, const lab::LabHooks& hooks) {
    if (!spec.contains("hold_until_file")) return true;
    const std::filesystem::path path = spec.at("hold_until_file").get<std::string>();
    while (!std::filesystem::exists(path)) {
        if (hooks.cancelled && hooks.cancelled()) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

// "cache" when the hooks had the packing, "generated" when it was made (and stored) here.
std::string obtainPacking(const std::string& key, const lab::LabHooks& hooks) {
    if (!hooks.loadPacking(key).empty()) return "cache";
    hooks.storePacking({.key = key,
                        .specJson = R"({"grains": 1})",
                        .text = "0 0 0 1\n",
                        .particles = 1,
                        .porosity = 0.48,
                        .coordinationNumber = 0.0});
    return "generated";
}

json runTestSpec(const json& spec, const lab::LabHooks& hooks) {
    const std::string packingKey = spec.at("packing_key").get<std::string>();
    const std::string packingSource = packingKey.empty() ? "" : obtainPacking(packingKey, hooks);
    const std::int64_t steps = spec.at("steps").get<std::int64_t>();
    const auto stepTime = std::chrono::milliseconds(spec.at("step_ms").get<std::int64_t>());
    for (std::int64_t step = 1; step <= steps; ++step) {
        if ((hooks.cancelled && hooks.cancelled()) ||
            (step == steps && !holdUntilFileExists(spec, hooks))) {
            return {{"status", "failed"}, {"reason", "cancelled"}, {"steps_done", step - 1}};
        }
        std::this_thread::sleep_for(stepTime);
        if (hooks.progress) {
            hooks.progress({.phase = "step " + std::to_string(step),
                            .percent = 100.0 * static_cast<double>(step) / steps});
        }
    }
    const std::string outcome = spec.at("outcome").get<std::string>();
    if (outcome == "throw") throw std::runtime_error("the test lab was told to throw");
    if (outcome == "fail") {
        return {{"status", "failed"},
                {"reason", "the test lab was told to fail"},
                {"steps_done", steps}};
    }
    return {{"status", "ok"},
            {"steps_done", steps},
            {"label", spec.at("label")},
            {"packing_source", packingSource},
            {"curve", {{"axial_strain", {0.0, 0.01, 0.02}}, {"deviator_kPa", {0.0, 50.0, 80.0}}}}};
}

}  // namespace

RunBackend scriptedRunBackend(std::shared_ptr<LabCalls> calls) {
    return {
        .canonicalSpec = canonicalTestSpec,
        .testKind = [](const json& canonical) { return canonical.at("test").get<std::string>(); },
        .engineVersion = kTestEngineVersion,
        .interpretationVersion = kTestInterpretationVersion,
        .run =
            [calls](const json& spec, const lab::LabHooks& hooks) {
                ++calls->runs;
                return runTestSpec(spec, hooks);
            },
    };
}

}  // namespace graincal::service::testing
