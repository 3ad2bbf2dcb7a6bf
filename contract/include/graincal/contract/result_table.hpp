#pragma once
// The results a run writes, declared once as tables of their keys: a shear stage
// (result.stages[k] of a biaxial or triaxial run), a shear result's top level and an oedometer's
// result, each key with its JSON pointer, type, unit, whether it may be null ("not measured"),
// when it is written at all and one line of documentation. The OpenAPI document's ShearStage,
// ShearResult and OedometerResult components and the README's result listings are made from the
// rows, and a test holds the lab report (lab/src/report.cpp) to them key for key. The names the
// readers read back are result_fields.hpp's; this says what every key is.
//
// Results are written, not validated: the tables have no defaults or ranges, only what a client
// needs to read a result.

#include <nlohmann/json.hpp>

#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace graincal::contract::detail {

enum class ResultType { number, integer, boolean, string, object, array };

/// One key of a result. A pointer steps into an array's entries with "[]" ("/stages/[]/K0");
/// an object's or an array's own row comes before the rows inside it.
struct ResultRow {
    std::string pointer{};  ///< from the object the table describes: "/peak/q_kPa"
    ResultType type = ResultType::number;
    std::string unit{};     ///< "kPa", "MPa", "deg", "1/s", "s"; "" for a ratio, a count or a text
    bool nullable = false;  ///< null is written for "not measured" (or "switched off")
    /// When the key is written at all; empty: always (in the modes `mode` names).
    std::string when{};
    std::string doc{};
    /// An array's entries: numbers (null where not finite), strings, objects (the rows under
    /// pointer + "/[]") or, with `reference`, another table's objects.
    ResultType items = ResultType::number;
    std::vector<std::string> choices{};  ///< a string's values, where they are a fixed few
    std::string reference{};             ///< the component an array's entries are ("ShearStage")
    /// "plane_strain" or "3d" for a key written in that mode only; empty: in both.
    std::string mode{};
};

struct ResultTable {
    std::string schemaName;  ///< "ShearStage", the OpenAPI component
    /// Where the table's object sits in a run's result ("result.stages[k]"), for the listing.
    std::string at;
    std::string description;
    /// The table's own object takes keys it does not declare (a whole result also carries the
    /// fields every run writes: status, spec, packing, ...); its nested objects never do.
    bool open = false;
    std::vector<ResultRow> rows;
};

/// The tables, in the order the document and the README give them: "ShearStage" (one confining
/// stress of a biaxial or triaxial result, result.stages[k]), "ShearResult" (a biaxial or
/// triaxial result's own keys around its stages), "OedometerResult" (an oedometer result's own
/// keys).
const std::vector<ResultTable>& resultTables();

/// The table of the component `schemaName`; throws std::logic_error for a name no table has.
const ResultTable& resultTable(std::string_view schemaName);

/// The OpenAPI component (JSON Schema) of the table: nested objects with their properties, the
/// keys always written required, undeclared keys refused below the table's own object.
nlohmann::json resultComponent(const ResultTable& table);

/// A Markdown table: key, type, unit, when written, what.
std::string resultMarkdown(const ResultTable& table);

/// Where `value` (the object the table describes, written in `mode`: "plane_strain" or "3d")
/// differs from the table, one line each: a key the table does not declare (the table's own
/// object included), a key always written that is missing, a value of another type. Empty when
/// it agrees. Entries of a referenced table are not looked into. `seen`, when given, gets the
/// pointer of every row the value has.
std::vector<std::string> resultMismatches(const ResultTable& table, const nlohmann::json& value,
                                          std::string_view mode,
                                          std::set<std::string>* seen = nullptr);

}  // namespace graincal::contract::detail
