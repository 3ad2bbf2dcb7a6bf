#pragma once
// A file of the source tree (GRAINCAL_SOURCE_DIR, set by the test's target) as text: for the
// tests that hold the repository's copies (README.md, contract/openapi.json, sample specs) to
// what the code makes.

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

namespace graincal {

/// `path` is relative to the top of the source tree; a file that cannot be read fails the test
/// and reads as "".
inline std::string sourceFile(const std::string& path) {
    std::ifstream in(std::string(GRAINCAL_SOURCE_DIR) + "/" + path);
    EXPECT_TRUE(in) << path;
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace graincal
