#include "graincal/contract/field_table.hpp"

#include "graincal/contract/spec_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace graincal::contract::detail {

using nlohmann::json;

namespace {

std::string parentOf(std::string_view pointer) {
    const auto slash = pointer.rfind('/');
    return std::string(slash == std::string_view::npos ? "" : pointer.substr(0, slash));
}

std::string keyOf(std::string_view pointer) {
    return std::string(pointer.substr(pointer.rfind('/') + 1));
}

std::string joined(const std::vector<std::string>& words) {
    std::string text;
    for (std::size_t k = 0; k < words.size(); ++k)
        text.append(k == 0 ? "" : k + 1 == words.size() ? " and " : ", ").append(words[k]);
    return text;
}

/// "is for biaxial and triaxial tests", "is for 3D samples": said from the row's `where`.
std::string refusal(const SpecTable& table, const FieldRow& row, const Variant& variant) {
    if (!row.elsewhere.empty()) return row.elsewhere;
    const bool testMissing =
        !row.where.tests.empty() &&
        std::ranges::find(row.where.tests, variant.test) == row.where.tests.end();
    if (testMissing) {
        const bool vowel =
            std::string_view("aeiou").find(variant.test.front()) != std::string::npos;
        std::string text = "is not a field of " + std::string(vowel ? "an " : "a ") + variant.test +
                           " " + table.name + "; ";
        return text.append(row.where.tests.size() == 1 ? "it is for the " : "it is for ")
            .append(joined(row.where.tests))
            .append(row.where.tests.size() == 1 ? " test" : " tests");
    }
    std::vector<std::string> modes;
    for (const auto& m : row.where.modes)
        modes.push_back(modeLabel(table, m));
    return "is not a field in " + modeLabel(table, variant.mode) + "; it is for " + joined(modes);
}

std::string typeWords(const FieldRow& row) {
    switch (row.type) {
        case FieldType::object:
        case FieldType::embedded:
            return "an object";
        case FieldType::number:
            return "a number";
        case FieldType::integer:
            return "a whole number";
        case FieldType::boolean:
            return "true or false";
        case FieldType::choice:
            return "a string";
        case FieldType::text:
            return "a non-empty string";
        case FieldType::numberList:
            return "a list of numbers";
        case FieldType::numberPair:
            return "a pair [lower, upper]";
    }
    return "a value";
}

std::string choiceList(const std::vector<std::string>& choices) {
    std::string list;
    for (const auto& c : choices)
        list.append(list.empty() ? "\"" : ", \"").append(c).append("\"");
    return list;
}

json readObject(const SpecTable& table, const json* object, const std::string& pointer,
                const Variant& variant);

/// Whether a row of the variant declares `pointer` (another row may declare it elsewhere).
bool declaredIn(const SpecTable& table, const std::string& pointer, const Variant& variant) {
    return std::ranges::any_of(table.rows, [&](const FieldRow& row) {
        return row.pointer == pointer && row.where.covers(variant);
    });
}

void readField(const SpecTable& table, Fields& fields, const FieldRow& row,
               const Variant& variant) {
    const std::string key = keyOf(row.pointer);
    const Range range = row.range.at(variant) ? *row.range.at(variant) : Range{-HUGE_VAL, HUGE_VAL};
    const json* fallback = row.fallback.at(variant);
    const bool given = fields.has(key);
    if (row.required && !given) {
        std::string message = "is required";
        if (row.type == FieldType::choice)
            message.append(": one of ").append(choiceList(*row.choices.at(variant)));
        throw SpecError(row.pointer, message);
    }
    switch (row.type) {
        case FieldType::object: {
            const json* inner = fields.object(key);
            if (row.nullable && !inner)
                fields.canonical()[key] = nullptr;
            else
                fields.canonical()[key] = readObject(table, inner, row.pointer, variant);
            return;
        }
        case FieldType::number:
            if (row.nullable && fallback && !fallback->is_null())
                fields.nullableNumber(key, fallback->get<double>(), range, row.unit);
            else if (row.nullable || !fallback || fallback->is_null())
                fields.optionalNumber(key, range, row.unit);
            else
                fields.number(key, fallback->get<double>(), range, row.unit);
            return;
        case FieldType::integer:
            fields.integer(key, fallback ? fallback->get<std::int64_t>() : 0,
                           std::int64_t(range.low), std::int64_t(range.high));
            return;
        case FieldType::boolean:
            fields.boolean(key, fallback && fallback->get<bool>());
            return;
        case FieldType::choice:
            fields.choice(key, fallback ? fallback->get<std::string>() : "",
                          *row.choices.at(variant));
            return;
        case FieldType::text:
            fields.optionalText(key);
            return;
        case FieldType::embedded: {
            const json* inner = fields.object(key);
            fields.canonical()[key] = inner ? *inner : json::object();
            return;
        }
        case FieldType::numberList:
        case FieldType::numberPair: {
            // Null (or absent) where the default is null: derived from the other fields.
            if (row.nullable && (!fallback || fallback->is_null()) && !fields.has(key)) {
                fields.object(key);  // read, so that finish() takes it as known
                fields.canonical()[key] = nullptr;
                return;
            }
            const auto values = fields.numbers(key,
                                               fallback && !fallback->is_null()
                                                   ? fallback->get<std::vector<double>>()
                                                   : std::vector<double>{},
                                               range, row.unit);
            if (row.type == FieldType::numberPair) {
                if (values.size() != 2)
                    throw SpecError(row.pointer, "must be a pair [lower, upper]");
                if (values[0] > values[1])
                    throw SpecError(row.pointer, "lower bound above the upper one");
            }
            return;
        }
    }
}

json readObject(const SpecTable& table, const json* object, const std::string& pointer,
                const Variant& variant) {
    Fields fields(object, pointer);
    for (const auto& row : table.rows) {
        if (parentOf(row.pointer) != pointer) continue;
        const std::string key = keyOf(row.pointer);
        const bool present = object && object->is_object() && object->contains(key);
        if (!row.where.covers(variant)) {
            if (present && !declaredIn(table, row.pointer, variant))
                throw SpecError(row.pointer, refusal(table, row, variant));
            continue;
        }
        // null means "derived" or "off", and only where the table says so: elsewhere it is
        // refused rather than silently taken as the default.
        if (present && (*object)[key].is_null() && !row.nullable)
            throw SpecError(row.pointer, "must be " + typeWords(row) + ", not null");
        readField(table, fields, row, variant);
    }
    return fields.finish();
}

}  // namespace

Variant chosenVariant(const SpecTable& table, const nlohmann::json& spec,
                      const std::string& selector) {
    const auto chosen = spec.is_object() ? spec.find(selector) : spec.end();
    if (chosen != spec.end() && chosen->is_string())
        for (const auto& variant : table.variants)
            if (variant.test == chosen->get<std::string>()) return variant;
    return table.variants.front();
}

std::string modeLabel(const SpecTable& table, const std::string& mode) {
    const auto label = table.modeLabels.find(mode);
    return label == table.modeLabels.end() ? mode : label->second;
}

bool Where::covers(const Variant& variant) const {
    const bool test = tests.empty() || std::ranges::find(tests, variant.test) != tests.end();
    const bool mode = modes.empty() || std::ranges::find(modes, variant.mode) != modes.end();
    return test && mode;
}

const FieldRow& SpecTable::row(std::string_view pointer) const {
    for (const auto& r : rows)
        if (r.pointer == pointer) return r;
    throw std::logic_error("the " + name + " table has no field " + std::string(pointer));
}

json canonicalise(const SpecTable& table, const json& spec, const Variant& variant) {
    try {
        if (!spec.is_object()) throw SpecError("/", "a " + table.name + " must be a JSON object");
        return readObject(table, &spec, "", variant);
    } catch (const SpecError& e) {
        if (table.at.empty()) throw;
        throw SpecError(table.at + (e.field() == "/" ? "" : e.field()), e.message());
    }
}

const json& canonicalValue(const SpecTable& table, const json& canonical,
                           std::string_view pointer) {
    table.row(pointer);
    const json::json_pointer at{std::string(pointer)};
    if (!canonical.contains(at))
        throw std::logic_error("the canonical " + table.name + " has no " + std::string(pointer) +
                               " in this variant");
    return canonical.at(at);
}

}  // namespace graincal::contract::detail
