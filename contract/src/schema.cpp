// JSON Schemas and listings made from a contract's table (spec_table.hpp). The schemas keep to
// the keywords JSON Schema draft-07 and 2020-12 (OpenAPI 3.1) share, so any validator reads
// them; what needs several fields at once is said in the description and checked by the server.

#include "graincal/contract/schema.hpp"

#include "graincal/contract/calibration_request_table.hpp"
#include "graincal/contract/curve_columns.hpp"
#include "graincal/contract/field_table.hpp"
#include "graincal/contract/lab_spec_table.hpp"
#include "graincal/contract/openapi_document.hpp"
#include "graincal/contract/result_table.hpp"
#include "graincal/contract/soil_report_request_table.hpp"
#include "graincal/contract/sweep_request_table.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace graincal::contract {

namespace detail {

namespace {

using nlohmann::json;

std::string parentOf(const std::string& pointer) {
    const auto slash = pointer.rfind('/');
    return slash == std::string::npos ? "" : pointer.substr(0, slash);
}

std::string keyOf(const std::string& pointer) {
    return pointer.substr(pointer.rfind('/') + 1);
}

std::string join(const std::vector<std::string>& words, const std::string& separator) {
    std::string text;
    for (const auto& w : words)
        text.append(text.empty() ? "" : separator).append(w);
    return text;
}

const char* typeName(FieldType type) {
    switch (type) {
        case FieldType::object:
        case FieldType::embedded:
            return "object";
        case FieldType::number:
            return "number";
        case FieldType::integer:
            return "integer";
        case FieldType::boolean:
            return "boolean";
        case FieldType::choice:
        case FieldType::text:
            return "string";
        case FieldType::numberList:
        case FieldType::numberPair:
            return "array";
    }
    return "null";
}

json typeOf(const FieldRow& row) {
    json type = typeName(row.type);
    if (row.type == FieldType::numberList) type = json::array({"array", "number"});
    if (row.nullable) type = type.is_array() ? type : json::array({type});
    if (row.nullable) type.push_back("null");
    return type;
}

void addBounds(json& schema, const Range& range, bool whole) {
    auto bound = [whole](double v) { return whole ? json(std::int64_t(v)) : json(v); };
    if (std::isfinite(range.low))
        schema[range.lowOpen ? "exclusiveMinimum" : "minimum"] = bound(range.low);
    if (std::isfinite(range.high))
        schema[range.highOpen ? "exclusiveMaximum" : "maximum"] = bound(range.high);
}

bool isSelector(const SpecTable& table, const FieldRow& row) {
    return !row.pointer.empty() &&
           (row.pointer == table.testPointer || row.pointer == table.modePointer);
}

std::string selectedValue(const SpecTable& table, const FieldRow& row, const Variant& variant) {
    return row.pointer == table.testPointer ? variant.test : variant.mode;
}

bool requiredIn(const SpecTable& table, const FieldRow& row, const Variant& variant) {
    if (row.required) return true;
    if (!isSelector(table, row)) return false;
    const json* fallback = row.fallback.at(variant);
    return !fallback || *fallback != selectedValue(table, row, variant);
}

json objectSchema(const SpecTable& table, const std::string& pointer, const Variant& variant);

/// The schema of one field in one variant, without its description (for the field listing).
json propertySchema(const SpecTable& table, const FieldRow& row, const Variant& variant) {
    if (row.type == FieldType::object) {
        json schema = objectSchema(table, row.pointer, variant);
        if (row.nullable) {
            schema["type"] = json::array({"object", "null"});
            schema["default"] = nullptr;
        }
        return schema;
    }
    if (row.type == FieldType::embedded)
        return {{"$ref", "#/components/schemas/" + *row.reference.at(variant)}};
    json schema = {{"type", typeOf(row)}};
    if (isSelector(table, row)) schema["const"] = selectedValue(table, row, variant);
    if (!row.unit.empty()) schema["x-unit"] = row.unit;
    const Range* range = row.range.at(variant);
    const bool whole = row.type == FieldType::integer;
    switch (row.type) {
        case FieldType::number:
        case FieldType::integer:
            if (range) addBounds(schema, *range, whole);
            break;
        case FieldType::choice:
            if (!isSelector(table, row)) schema["enum"] = *row.choices.at(variant);
            break;
        case FieldType::text:
            schema["minLength"] = 1;
            break;
        case FieldType::numberList:
        case FieldType::numberPair: {
            json item = {{"type", "number"}};
            if (range) addBounds(item, *range, false);
            schema["items"] = item;
            const bool pair = row.type == FieldType::numberPair;
            schema["minItems"] = pair ? 2 : 1;
            schema["maxItems"] = pair ? 2 : 10000;
            if (!pair && range) addBounds(schema, *range, false);
            break;
        }
        default:
            break;
    }
    if (const json* fallback = row.fallback.at(variant); fallback && !row.required)
        schema["default"] = *fallback;
    if (const json* example = row.example.at(variant); example && !example->is_null())
        schema["examples"] = json::array({*example});
    return schema;
}

json objectSchema(const SpecTable& table, const std::string& pointer, const Variant& variant) {
    json properties = json::object();
    json required = json::array();
    for (const auto& row : table.rows) {
        if (parentOf(row.pointer) != pointer || !row.where.covers(variant)) continue;
        json property = propertySchema(table, row, variant);
        property["description"] = row.doc;
        properties[keyOf(row.pointer)] = property;
        if (requiredIn(table, row, variant)) required.push_back(keyOf(row.pointer));
    }
    json schema = {{"type", "object"}, {"properties", properties}, {"additionalProperties", false}};
    if (!required.empty()) schema["required"] = required;
    return schema;
}

std::string describeAll(const SpecTable& table) {
    std::string text = table.description;
    if (!table.crossChecks.empty())
        text.append(" Checked by the server beyond this schema: ")
            .append(join(table.crossChecks, "; "))
            .append(".");
    return text;
}

// ---- Markdown ----

std::string showValue(const json& value) {
    if (value.is_number_integer()) return std::to_string(value.get<std::int64_t>());
    if (value.is_number()) return showNumber(value.get<double>());
    if (value.is_string()) return "\"" + value.get<std::string>() + "\"";
    if (!value.is_array()) return value.dump();
    std::vector<std::string> items;
    for (std::size_t k = 0; k < value.size(); ++k) {
        if (value.size() > 8 && k >= 3 && k + 1 < value.size()) {
            if (k == 3) items.push_back("…");
            continue;
        }
        items.push_back(showValue(value[k]));
    }
    return "[" + join(items, ", ") + "]";
}

std::string allowed(const FieldRow& row, const Variant& variant) {
    const Range* range = row.range.at(variant);
    std::string text;
    switch (row.type) {
        case FieldType::object:
            text = "an object";
            break;
        case FieldType::embedded:
            text = "an object: " + *row.reference.at(variant);
            break;
        case FieldType::number:
            text = range ? range->describe(row.unit) : "a number";
            break;
        case FieldType::integer:
            text = "[" + std::to_string(std::int64_t(range->low)) + ", " +
                   std::to_string(std::int64_t(range->high)) + "], whole";
            break;
        case FieldType::boolean:
            text = "true, false";
            break;
        case FieldType::choice: {
            std::vector<std::string> quoted;
            for (const auto& c : *row.choices.at(variant))
                quoted.push_back("\"" + c + "\"");
            text = join(quoted, ", ");
            break;
        }
        case FieldType::text:
            text = "a non-empty string";
            break;
        case FieldType::numberList:
            text = "one or more, each in " + range->describe(row.unit);
            break;
        case FieldType::numberPair:
            text = "[lower, upper], each in " + range->describe(row.unit);
            break;
    }
    return row.nullable ? text + ", or null" : text;
}

/// Names a set of variants: a mode when it is all of that mode's, else the tests.
std::string variantsLabel(const SpecTable& table, const FieldRow& row,
                          const std::vector<Variant>& chosen) {
    std::vector<std::string> modes;
    for (const auto& v : table.variants)
        if (std::ranges::find(modes, v.mode) == modes.end()) modes.push_back(v.mode);
    for (const std::string& mode : modes) {
        std::size_t inMode = 0;
        for (const auto& v : table.variants)
            inMode += row.where.covers(v) && v.mode == mode;
        const bool all =
            std::ranges::all_of(chosen, [&](const Variant& v) { return v.mode == mode; });
        if (all && chosen.size() == inMode && !table.modePointer.empty())
            return modeLabel(table, mode);
    }
    std::vector<std::string> names;
    for (const auto& v : chosen) {
        const bool wholeTest = std::ranges::all_of(table.variants, [&](const Variant& other) {
            return other.test != v.test || std::ranges::any_of(chosen, [&](const Variant& c) {
                       return c.test == other.test && c.mode == other.mode;
                   });
        });
        const std::string name = wholeTest ? v.test : v.test + " in " + modeLabel(table, v.mode);
        if (std::ranges::find(names, name) == names.end()) names.push_back(name);
    }
    return join(names, ", ");
}

/// One cell: the text of each variant, grouped where variants agree.
template <class Text>
std::string cell(const SpecTable& table, const FieldRow& row, Text text) {
    std::vector<std::pair<std::string, std::vector<Variant>>> groups;
    for (const auto& v : table.variants) {
        if (!row.where.covers(v)) continue;
        const std::string t = text(v);
        auto it = std::ranges::find_if(groups, [&](const auto& g) { return g.first == t; });
        if (it == groups.end())
            groups.push_back({t, {v}});
        else
            it->second.push_back(v);
    }
    if (groups.size() == 1) return groups.front().first;
    std::vector<std::string> parts;
    for (const auto& [t, variants] : groups)
        parts.push_back(t + " (" + variantsLabel(table, row, variants) + ")");
    return join(parts, "; ");
}

std::string whereLabel(const SpecTable& table, const FieldRow& row) {
    if (row.where.tests.empty() && row.where.modes.empty()) return "all";
    std::vector<std::string> words = row.where.tests;
    for (const auto& m : row.where.modes)
        words.push_back(modeLabel(table, m));
    return join(words, ", ");
}

/// Where the schema of the object field `pointer` sits inside a variant's schema.
json& schemaAt(json& components, const std::string& variantComponent, const std::string& pointer) {
    json* schema = &components[variantComponent];
    std::size_t from = 1;
    while (from <= pointer.size()) {
        const auto slash = pointer.find('/', from);
        const std::string key = pointer.substr(from, slash - from);
        schema = &(*schema)["properties"][key];
        if (slash == std::string::npos) break;
        if (schema->contains("$ref")) {
            const std::string ref = (*schema)["$ref"];
            schema = &components[ref.substr(ref.rfind('/') + 1)];
        }
        from = slash + 1;
    }
    return *schema;
}

/// The object fields become components of their own ("LabSpec.material"), one per distinct
/// form ("LabSpec.sample.plane_strain" and ".3d" where the modes differ), referred to from each
/// variant: the variants' shared parts are written once. Deepest first, so an object refers to
/// the components of those inside it.
void factorObjects(const SpecTable& table, json& components) {
    std::vector<const FieldRow*> objects;
    for (const auto& row : table.rows)
        if (row.type == FieldType::object) objects.push_back(&row);
    std::ranges::stable_sort(objects, [](const FieldRow* a, const FieldRow* b) {
        return std::ranges::count(a->pointer, '/') > std::ranges::count(b->pointer, '/');
    });
    for (const FieldRow* row : objects) {
        std::vector<std::pair<json, std::vector<Variant>>> forms;
        for (const auto& v : table.variants) {
            if (!row->where.covers(v)) continue;
            json schema =
                schemaAt(components, table.schemaName + "." + variantName(table, v), row->pointer);
            schema.erase("description");
            auto it = std::ranges::find_if(forms, [&](const auto& f) { return f.first == schema; });
            if (it == forms.end())
                forms.push_back({schema, {v}});
            else
                it->second.push_back(v);
        }
        std::string dotted = row->pointer.substr(1);
        std::ranges::replace(dotted, '/', '.');
        for (const auto& [schema, variants] : forms) {
            std::string name = table.schemaName + "." + dotted;
            if (forms.size() > 1) {
                std::vector<std::string> names;
                for (const auto& v : variants)
                    names.push_back(variantName(table, v));
                const bool oneMode = std::ranges::all_of(
                    variants, [&](const Variant& v) { return v.mode == variants.front().mode; });
                name += "." + (oneMode ? variants.front().mode : join(names, "_"));
            }
            components[name] = schema;
            for (const auto& v : variants)
                schemaAt(components, table.schemaName + "." + variantName(table, v),
                         row->pointer) = {{"$ref", "#/components/schemas/" + name},
                                          {"description", row->doc}};
        }
    }
}

}  // namespace

std::string variantName(const SpecTable& table, const Variant& variant) {
    const auto sameTest = std::ranges::count_if(
        table.variants, [&](const Variant& v) { return v.test == variant.test; });
    return sameTest > 1 ? variant.test + "." + variant.mode : variant.test;
}

json variantSchema(const SpecTable& table, const Variant& variant) {
    json schema = objectSchema(table, "", variant);
    schema["title"] = table.schemaName + "." + variantName(table, variant);
    return schema;
}

json schemaComponents(const SpecTable& table) {
    json components = json::object();
    json oneOf = json::array();
    for (const auto& v : table.variants) {
        const std::string name = table.schemaName + "." + variantName(table, v);
        oneOf.push_back({{"$ref", "#/components/schemas/" + name}});
        components[name] = variantSchema(table, v);
    }
    factorObjects(table, components);
    components[table.schemaName] = {{"description", describeAll(table)}, {"oneOf", oneOf}};
    return components;
}

json selfContainedSchema(const SpecTable& table) {
    json oneOf = json::array();
    for (const auto& v : table.variants)
        oneOf.push_back(variantSchema(table, v));
    return {{"$schema", "https://json-schema.org/draft/2020-12/schema"},
            {"title", table.schemaName},
            {"description", describeAll(table)},
            {"oneOf", oneOf}};
}

json fieldListing(const SpecTable& table) {
    json rows = json::array();
    for (const auto& row : table.rows) {
        json variants = json::object();
        for (const auto& v : table.variants) {
            if (!row.where.covers(v)) continue;
            json property = propertySchema(table, row, v);
            property.erase("properties");
            property.erase("additionalProperties");
            property.erase("required");
            variants[variantName(table, v)] = property;
        }
        rows.push_back({{"pointer", table.at + row.pointer},
                        {"type", typeName(row.type)},
                        {"unit", row.unit},
                        {"nullable", row.nullable},
                        {"required", row.required},
                        {"doc", row.doc},
                        {"variants", variants}});
    }
    return rows;
}

std::string markdownListing(const SpecTable& table) {
    std::string text =
        "| field | unit | default | allowed | in | what |\n|---|---|---|---|---|---|\n";
    for (const auto& row : table.rows) {
        const std::string fallback = cell(table, row, [&](const Variant& v) -> std::string {
            if (row.type == FieldType::embedded) return "";
            if (row.type == FieldType::object && !row.nullable) return "";
            if (row.required) return "required";
            const json* f = row.fallback.at(v);
            return f ? showValue(*f) : "";
        });
        text.append("| `")
            .append(table.at + row.pointer)
            .append("` | ")
            .append(row.unit)
            .append(" | ")
            .append(fallback)
            .append(" | ")
            .append(cell(table, row, [&](const Variant& v) { return allowed(row, v); }))
            .append(" | ")
            .append(whereLabel(table, row))
            .append(" | ")
            .append(row.doc)
            .append(" |\n");
    }
    return text;
}

}  // namespace detail

nlohmann::json labSpecComponents() {
    return detail::schemaComponents(detail::labSpecTable());
}

nlohmann::json specSchemaDocument() {
    auto entry = [](const detail::SpecTable& table) -> nlohmann::json {
        return {{"json_schema", detail::selfContainedSchema(table)},
                {"fields", detail::fieldListing(table)}};
    };
    return {{"lab_spec", entry(detail::labSpecTable())},
            {"calibration_request", entry(detail::calibrationRequestTable())},
            {"sweep_request", entry(detail::sweepRequestTable())},
            {"sweep_design", entry(detail::sweepDesignTable())},
            {"soil_report_request", entry(detail::soilReportRequestTable())}};
}

nlohmann::ordered_json openApiFromTables() {
    auto document = nlohmann::ordered_json::parse(contract::openApiSource());
    auto& schemas = document["components"]["schemas"];
    for (const auto* table :
         {&detail::labSpecTable(), &detail::calibrationRequestTable(), &detail::sweepRequestTable(),
          &detail::sweepDesignTable(), &detail::soilReportRequestTable()}) {
        const nlohmann::json components = detail::schemaComponents(*table);
        for (const auto& [name, schema] : components.items())
            schemas[name] = nlohmann::ordered_json::parse(schema.dump());
    }
    schemas["CurveColumns"] = nlohmann::ordered_json::parse(detail::curveColumnsComponent().dump());
    for (const auto& table : detail::resultTables())
        schemas[table.schemaName] =
            nlohmann::ordered_json::parse(detail::resultComponent(table).dump());
    return document;
}

std::vector<std::pair<std::string, std::string>> readmeListings() {
    return {
        {"lab-spec-fields", labSpecMarkdown()},
        {"calibration-request-fields", detail::markdownListing(detail::calibrationRequestTable())},
        // The design's own table follows the request's: its rows are the request's /design.
        {"sweep-request-fields", detail::markdownListing(detail::sweepRequestTable()) + "\n" +
                                     detail::markdownListing(detail::sweepDesignTable())},
        {"soil-report-request-fields", detail::markdownListing(detail::soilReportRequestTable())},
        // What a run reports: a shear stage, a shear result's top level, an oedometer result.
        {"result-fields", [] {
             std::string text;
             for (const auto& table : detail::resultTables())
                 text.append(text.empty() ? "" : "\n").append(detail::resultMarkdown(table));
             return text;
         }()}};
}

std::string labSpecMarkdown() {
    return detail::markdownListing(detail::labSpecTable());
}

}  // namespace graincal::contract
