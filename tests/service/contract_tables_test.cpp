// Every contract is declared once: a field added to (or taken from) a table shows in each thing
// made from it — validation, the OpenAPI schema, the README listing — and the copies kept in the
// repository (contract/openapi.json, README.md) are exactly what the tables make.

#include <gtest/gtest.h>

#include "graincal/contract/calibration_request_table.hpp"
#include "graincal/contract/lab_spec_table.hpp"
#include "graincal/contract/openapi_document.hpp"
#include "graincal/contract/schema.hpp"
#include "graincal/contract/spec_error.hpp"
#include "graincal/contract/sweep_request_table.hpp"
#include "source_file.hpp"

#include <functional>
#include <set>

namespace graincal::contract::detail {
namespace {

using nlohmann::json;

struct TableCase {
    const SpecTable* table;
    json minimal;  ///< the smallest valid request of the first variant
    std::string objectPointer;
    std::string component;  ///< where the object's schema is
};

std::vector<TableCase> tableCases() {
    return {
        {&labSpecTable(), {{"test", "biaxial"}}, "/numerics", "LabSpec.numerics"},
        {&calibrationRequestTable(),
         {{"targets", {{"friction_deg", 30}}}},
         "/budget",
         "CalibrationRequest.budget"},
        {&sweepRequestTable(), {{"design", json::object()}}, "/material", "SweepRequest.material"},
        // The design's rows sit at its root; a grid is its first variant.
        {&sweepDesignTable(), json::object(), "", "SweepRequest.design.grid"}};
}

/// Refuses the request, naming `field`.
void expectRefused(const SpecTable& table, const json& request, const std::string& field) {
    try {
        canonicalise(table, request, table.variants.front());
        ADD_FAILURE() << request.dump() << " was taken";
    } catch (const SpecError& e) {
        EXPECT_EQ(e.field(), field) << e.what();
    }
}

TEST(ContractTables, AFieldAddedToATableIsValidatedSchemedAndListed) {
    for (const auto& c : tableCases()) {
        SpecTable table = *c.table;
        const std::string pointer = c.objectPointer + "/spare_hours";
        table.rows.push_back({.pointer = pointer,
                              .unit = "h",
                              .fallback = 2.0,
                              .range = Range{0, 10, true, false},
                              .doc = "a field the table did not have"});
        const json canonical = canonicalise(table, c.minimal, table.variants.front());
        EXPECT_EQ(canonical.at(json::json_pointer(pointer)), 2.0) << table.name;
        json tooMany = c.minimal;
        tooMany[json::json_pointer(pointer)] = 11;
        expectRefused(table, tooMany, table.at + pointer);
        const json property = schemaComponents(table)[c.component]["properties"]["spare_hours"];
        EXPECT_EQ(property["default"], 2.0) << table.name;
        EXPECT_EQ(property["maximum"], 10.0) << table.name;
        EXPECT_EQ(property["exclusiveMinimum"], 0.0) << table.name;
        EXPECT_EQ(property["x-unit"], "h") << table.name;
        EXPECT_NE(
            markdownListing(table).find("| `" + table.at + pointer + "` | h | 2 | (0, 10] h |"),
            std::string::npos)
            << markdownListing(table);
    }
}

TEST(ContractTables, AFieldTakenFromATableIsRefusedAndNoLongerSchemedOrListed) {
    for (const auto& c : tableCases()) {
        SpecTable table = *c.table;
        const auto taken = std::ranges::find_if(table.rows, [&](const FieldRow& row) {
            return row.pointer.rfind(c.objectPointer + "/", 0) == 0;
        });
        ASSERT_NE(taken, table.rows.end());
        const std::string pointer = taken->pointer;
        const std::string key = pointer.substr(pointer.rfind('/') + 1);
        // Given at its default, which the full table takes.
        json given = c.minimal;
        given[json::json_pointer(pointer)] = *taken->fallback.at(table.variants.front());
        EXPECT_NO_THROW(canonicalise(*c.table, given, table.variants.front())) << pointer;
        table.rows.erase(taken);
        expectRefused(table, given, table.at + pointer);
        EXPECT_FALSE(schemaComponents(table)[c.component]["properties"].contains(key)) << pointer;
        EXPECT_EQ(markdownListing(table).find("| `" + table.at + pointer + "` |"),
                  std::string::npos)
            << pointer;
    }
}

TEST(ContractTables, TheRepositorysOpenApiDocumentIsTheGeneratedOne) {
    const auto repository = nlohmann::ordered_json::parse(contract::openApiDocument());
    const auto generated = openApiFromTables();
    EXPECT_EQ(repository, generated)
        << "contract/openapi.json is not what the tables and contract/openapi_source.json make: "
           "`graincal schema --openapi contract/openapi.json` rewrites it";
    EXPECT_EQ(sourceFile("contract/openapi.json"), generated.dump(2) + "\n");
}

TEST(ContractTables, EveryReferenceOfTheDocumentNamesOneOfItsSchemas) {
    const json document = json::parse(openApiFromTables().dump());
    const json& schemas = document["components"]["schemas"];
    std::function<void(const json&)> visit = [&](const json& node) {
        if (node.is_object()) {
            if (const auto ref = node.find("$ref"); ref != node.end()) {
                const std::string target = *ref;
                const std::string prefix = "#/components/schemas/";
                if (target.rfind(prefix, 0) == 0) {
                    EXPECT_TRUE(schemas.contains(target.substr(prefix.size()))) << target;
                }
            }
            for (const auto& [key, value] : node.items())
                visit(value);
        } else if (node.is_array()) {
            for (const auto& value : node)
                visit(value);
        }
    };
    visit(document);
}

TEST(ContractTables, TheCurveColumnsAreDeclaredInTheDocument) {
    const json columns =
        json::parse(openApiFromTables().dump())["components"]["schemas"]["CurveColumns"];
    ASSERT_EQ(columns["x-columns"]["shear"].size(), 13u);
    EXPECT_EQ(columns["x-columns"]["shear"][0], "axial_strain");
    ASSERT_EQ(columns["x-columns"]["oedometer"].size(), 13u);
    EXPECT_EQ(columns["x-columns"]["oedometer"][0], "goal_kPa");
}

TEST(ContractTables, ARunsResultIsDescribedKeyByKey) {
    const json schemas = json::parse(openApiFromTables().dump())["components"]["schemas"];
    const json& result = schemas["Run"]["allOf"][1]["properties"]["result"];
    std::set<std::string> references;
    for (const auto& choice : result["anyOf"])
        if (choice.contains("$ref")) references.insert(choice["$ref"].get<std::string>());
    EXPECT_EQ(references, (std::set<std::string>{"#/components/schemas/ShearResult",
                                                 "#/components/schemas/OedometerResult"}));
    EXPECT_EQ(schemas["ShearResult"]["properties"]["stages"]["items"]["$ref"],
              "#/components/schemas/ShearStage");
    // A key of a nested object, with its unit and "not measured" as null.
    const json& e50 = schemas["ShearStage"]["properties"]["definitions"]["properties"]["E_MPa"]
                             ["properties"]["E50"];
    EXPECT_EQ(e50["type"], json({"number", "null"}));
    EXPECT_EQ(e50["x-unit"], "MPa");
    EXPECT_EQ(schemas["ShearStage"]["additionalProperties"], false);
    EXPECT_EQ(
        schemas["OedometerResult"]["properties"]["stages"]["items"]["properties"]["steps"]["type"],
        "integer");
    bool listed = false;
    for (const auto& [name, markdown] : readmeListings())
        listed = listed || (name == "result-fields" &&
                            markdown.find("| `/definitions/E_MPa/E50` | number or null | MPa |") !=
                                std::string::npos);
    EXPECT_TRUE(listed) << "the README's result listing has no row for E50";
}

TEST(ContractTables, TheReadmeHoldsEveryGeneratedListing) {
    const std::string readme = sourceFile("README.md");
    for (const auto& [name, markdown] : readmeListings())
        EXPECT_NE(
            readme.find("<!-- " + name + ":begin -->\n" + markdown + "<!-- " + name + ":end -->"),
            std::string::npos)
            << name << ": `graincal schema --readme README.md` rewrites it";
}

}  // namespace
}  // namespace graincal::contract::detail
