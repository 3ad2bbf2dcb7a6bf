#include "graincal/contract/result_fields.hpp"

namespace graincal::contract::result {

using nlohmann::json;

std::string Field::pointer() const {
    std::string out;
    for (const auto key : keys)
        out += "/" + std::string(key);
    return out;
}

const std::vector<const Field*>& shearStageFields() {
    static const std::vector<const Field*> fields = {&stage::status,
                                                     &stage::reason,
                                                     &stage::isotropicPorosity,
                                                     &stage::peakFrictionDeg,
                                                     &stage::residualFrictionDeg,
                                                     &stage::youngModulusMPa,
                                                     &stage::youngModulus50MPa,
                                                     &stage::poissonRatio,
                                                     &stage::initialModulusMPa,
                                                     &stage::secantModulus50MPa};
    return fields;
}

const json& read(const json& object, const Field& field, std::string_view where) {
    static const json null;
    const json* at = &object;
    std::string pointer(where);
    for (const auto key : field.keys) {
        if (at->is_null()) return null;
        pointer += "/" + std::string(key);
        if (!at->is_object())
            throw ResultFieldError(
                pointer, "is read inside a " + std::string(at->type_name()) + ", not an object");
        const auto it = at->find(key);
        if (it == at->end())
            throw ResultFieldError(pointer,
                                   "is missing: the lab report no longer writes what its readers "
                                   "read (graincal/service/result_fields.hpp)");
        at = &*it;
    }
    return *at;
}

std::optional<double> readNumber(const json& object, const Field& field, std::string_view where) {
    const json& value = read(object, field, where);
    if (value.is_null()) return std::nullopt;
    if (!value.is_number())
        throw ResultFieldError(std::string(where) + field.pointer(),
                               "is a " + std::string(value.type_name()) + ", not a number");
    return value.get<double>();
}

std::string readText(const json& object, const Field& field, std::string_view where) {
    const json& value = read(object, field, where);
    if (!value.is_string())
        throw ResultFieldError(std::string(where) + field.pointer(),
                               "is a " + std::string(value.type_name()) + ", not a string");
    return value.get<std::string>();
}

}  // namespace graincal::contract::result
