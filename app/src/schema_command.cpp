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

struct SchemaOptions {
    bool markdown = false;
    std::string openapi;
    std::string readme;
};

/// The whole document, as the tables and the hand-kept source make it.
void rewriteOpenApi(const std::string& path) {
    writeTextFile(path, contract::openApiFromTables().dump(2) + "\n");
}

/// Each generated listing of the README, between its two markers.
void rewriteReadme(const std::string& path) {
    std::string text = readTextFile(path);
    for (const auto& [name, markdown] : contract::readmeListings()) {
        const std::string begin = "<!-- " + name + ":begin -->\n";
        const std::string end = "<!-- " + name + ":end -->";
        const auto from = text.find(begin);
        const auto to = text.find(end);
        if (from == std::string::npos || to == std::string::npos || to < from)
            throw std::runtime_error(path + " has no " + begin + "..." + end + " section");
        text.replace(from + begin.size(), to - from - begin.size(), markdown);
    }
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
        std::cout << contract::labSpecMarkdown();
    else if (options.openapi.empty() && options.readme.empty())
        std::cout << contract::specSchemaDocument().dump(2) << "\n";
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
                        "Write the whole OpenAPI document (contract/openapi.json) from the "
                        "tables and contract/openapi_source.json");
    command->add_option("--readme", options->readme,
                        "Rewrite the field listings of this README (README.md)");
}

}  // namespace graincal::cli
