// GET /api/schema and the OpenAPI document carry the lab spec exactly as the table the server
// validates with declares it: a client building a spec from either gets the server's defaults,
// bounds and fields.

#include <gtest/gtest.h>

#include "graincal/contract/schema.hpp"
#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

using nlohmann::json;

using SchemaApi = ServerApiTest;

TEST_F(SchemaApi, TheOpenApiDocumentHoldsTheTablesLabSpec) {
    const Reply reply = get(port(), "/api/openapi.json");
    ASSERT_EQ(reply.status, 200);
    const json document = reply.json();
    ASSERT_EQ(document["openapi"], "3.1.0");
    const json& schemas = document["components"]["schemas"];
    const json generated = contract::labSpecComponents();
    const std::string fix =
        "; the table is the reference: `graincal schema --openapi "
        "contract/openapi.json` rewrites the document";
    for (const auto& [name, schema] : generated.items()) {
        ASSERT_TRUE(schemas.contains(name)) << "the document has no " << name << fix;
        EXPECT_EQ(schemas[name], schema) << name << " differs from the table" << fix;
    }
    for (const auto& [name, schema] : schemas.items()) {
        if (name.rfind("LabSpec", 0) == 0) {
            EXPECT_TRUE(generated.contains(name)) << name << " is not in the table" << fix;
        }
    }
    // Every variant is reachable from LabSpec, and a run's spec refers to it.
    EXPECT_EQ(schemas["LabSpec"]["oneOf"].size(), 6u);
    EXPECT_EQ(document["paths"]["/api/runs"]["post"]["requestBody"]["content"]["application/json"]
                      ["schema"]["$ref"],
              "#/components/schemas/LabSpec");
}

TEST_F(SchemaApi, TheSchemaRouteGivesEveryFieldItsDefaultAndBoundsPerTest) {
    const Reply reply = get(port(), "/api/schema");
    ASSERT_EQ(reply.status, 200);
    EXPECT_EQ(reply.header("content-type"), "application/json");
    const json lab = reply.json()["lab_spec"];
    ASSERT_EQ(lab["json_schema"]["oneOf"].size(), 6u);
    json porosity;
    for (const auto& field : lab["fields"])
        if (field["pointer"] == "/sample/porosity") porosity = field;
    ASSERT_TRUE(porosity.is_object());
    // Porosity stands aside for the relative density, which has the default; its bounds per mode.
    EXPECT_TRUE(porosity["variants"]["triaxial"]["default"].is_null());
    EXPECT_EQ(porosity["variants"]["triaxial"]["minimum"], 0.33);
    EXPECT_TRUE(porosity["variants"]["biaxial"]["default"].is_null());
    EXPECT_EQ(porosity["variants"]["biaxial"]["maximum"], 0.30);
    json density;
    for (const auto& field : lab["fields"])
        if (field["pointer"] == "/sample/relative_density") density = field;
    ASSERT_TRUE(density.is_object());
    EXPECT_EQ(density["variants"]["biaxial"]["default"], 0.9);
    EXPECT_EQ(density["variants"]["triaxial"]["maximum"], 1.0);
    const json& biaxial = lab["json_schema"]["oneOf"][4];
    EXPECT_EQ(biaxial["properties"]["test"]["const"], "biaxial");
    EXPECT_EQ(biaxial["properties"]["material"]["properties"]["E_MPa"]["exclusiveMinimum"], 0.0);
    EXPECT_EQ(biaxial["properties"]["material"]["properties"]["E_MPa"]["default"], 800.0);
    EXPECT_FALSE(biaxial["properties"]["sample"]["properties"].contains("depth_mm"));
    EXPECT_EQ(biaxial["additionalProperties"], false);
}

}  // namespace
}  // namespace graincal::service::testing
