// graincal schema: the contracts' fields as a client reads them, and the two files that carry
// copies of them (the OpenAPI document, the README's listing) rewritten from the tables. A
// test fails while either file differs from what this writes.

#include "command_files.hpp"
#include "commands.hpp"
#include "graincal/contract/schema.hpp"
#include "subcommand.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace graincal::cli {

namespace {

using ordered = nlohmann::ordered_json;

struct SchemaOptions {
    bool markdown = false;
    std::string openapi;
    std::string readme;
};

/// The document's schemas with the generated ones in place of their old copies (at the first
/// one's position; at the end when there was none), every other entry kept in its order.
void rewriteOpenApi(const std::string& path) {
    ordered document = ordered::parse(readTextFile(path));
    const ordered generated = ordered::parse(service::labSpecComponents().dump());
    auto isGenerated = [&](const std::string& name) { return generated.contains(name); };
    const std::string family = "LabSpec.";
    ordered schemas = ordered::object();
    bool placed = false;
    for (const auto& [name, schema] : document["components"]["schemas"].items()) {
        const bool ours = isGenerated(name) || name.rfind(family, 0) == 0;
        if (!ours) {
            schemas[name] = schema;
            continue;
        }
        if (placed) continue;
        for (const auto& [generatedName, generatedSchema] : generated.items())
            schemas[generatedName] = generatedSchema;
        placed = true;
    }
    if (!placed)
        for (const auto& [generatedName, generatedSchema] : generated.items())
            schemas[generatedName] = generatedSchema;
    document["components"]["schemas"] = schemas;
    writeTextFile(path, document.dump(2) + "\n");
}

/// The README's listing between its two markers.
void rewriteReadme(const std::string& path) {
    const std::string begin = "<!-- lab-spec-fields:begin -->\n";
    const std::string end = "<!-- lab-spec-fields:end -->";
    std::string text = readTextFile(path);
    const auto from = text.find(begin);
    const auto to = text.find(end);
    if (from == std::string::npos || to == std::string::npos || to < from)
        throw std::runtime_error(path + " has no " + begin + "..." + end + " section");
    text.replace(from + begin.size(), to - from - begin.size(), service::labSpecMarkdown());
    writeTextFile(path, text);
}

int schema(const SchemaOptions& options) {
    try {
        if (!options.openapi.empty()) rewriteOpenApi(options.openapi);
        if (!options.readme.empty()) rewriteReadme(options.readme);
    } catch (const std::exception& e) {
        std::cerr << "graincal schema: " << e.what() << "\n";
        return 1;
    }
    if (options.markdown)
        std::cout << service::labSpecMarkdown();
    else if (options.openapi.empty() && options.readme.empty())
        std::cout << service::specSchemaDocument().dump(2) << "\n";
    return 0;
}

}  // namespace

void addSchemaCommand(CLI::App& app, int& exitCode) {
    const auto [command, options] = addSubcommand<SchemaOptions>(
        app, exitCode, "schema",
        "Print the contracts' fields (GET /api/schema), or rewrite the copies of them in the "
        "OpenAPI document and the README from the tables the server validates with",
        schema);
    command->add_flag("--markdown", options->markdown, "Print the README's field listing");
    command->add_option("--openapi", options->openapi,
                        "Rewrite the generated schemas of this OpenAPI document "
                        "(contract/openapi.json)");
    command->add_option("--readme", options->readme,
                        "Rewrite the field listing of this README (README.md)");
}

}  // namespace graincal::cli
