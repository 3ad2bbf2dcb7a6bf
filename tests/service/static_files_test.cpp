// The web page's files: index.html at /, content types by extension, directories answered by
// their index.html, and no file without a web root.

#include <gtest/gtest.h>

#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

class StaticFiles : public ::testing::Test {
  protected:
    StaticFiles() : server_(withWebRoot()) {}

    ServerOptions withWebRoot() {
        ServerOptions options = testServerOptions(directory_.path());
        options.webRoot = makeWebRoot(directory_.path());
        return options;
    }

    TemporaryDirectory directory_;
    ServerUnderTest server_;
};

TEST_F(StaticFiles, RootServesIndexHtml) {
    const Reply reply = get(server_.port(), "/");
    ASSERT_EQ(reply.status, 200);
    EXPECT_EQ(reply.header("content-type"), "text/html; charset=utf-8");
    EXPECT_EQ(reply.header("x-content-type-options"), "nosniff");
    EXPECT_EQ(reply.body, "<!doctype html><title>graincal</title>");
}

TEST_F(StaticFiles, ContentTypesFollowTheExtension) {
    const std::map<std::string, std::string> expected = {
        {"/index.html", "text/html; charset=utf-8"},
        {"/app.js", "text/javascript; charset=utf-8"},
        {"/style.css", "text/css; charset=utf-8"},
        {"/logo.svg", "image/svg+xml"},
    };
    for (const auto& [path, type] : expected) {
        const Reply reply = get(server_.port(), path);
        EXPECT_EQ(reply.status, 200) << path;
        EXPECT_EQ(reply.header("content-type"), type) << path;
    }
}

TEST_F(StaticFiles, DirectoryServesItsIndexHtml) {
    EXPECT_EQ(get(server_.port(), "/sub/").body, "<p>sub</p>");
    EXPECT_EQ(get(server_.port(), "/sub").body, "<p>sub</p>");
}

TEST_F(StaticFiles, HeadAnswersWithoutABody) {
    const Reply reply = sendRaw(server_.port(), buildRequest("HEAD", "/app.js"));
    EXPECT_EQ(reply.status, 200);
    EXPECT_EQ(reply.header("content-type"), "text/javascript; charset=utf-8");
    EXPECT_TRUE(reply.body.empty());
}

TEST(StaticFilesWithoutRoot, AnswerNotFoundSayingHowToServeThePage) {
    TemporaryDirectory directory;
    ServerUnderTest server(testServerOptions(directory.path()));
    const Reply reply = get(server.port(), "/");
    EXPECT_EQ(reply.status, 404);
    EXPECT_NE(reply.json()["error"].get<std::string>().find("--web"), std::string::npos);
    EXPECT_EQ(get(server.port(), "/api/health").status, 200);
}

TEST(StaticFilesWithoutRoot, MissingWebRootRefusesToStart) {
    TemporaryDirectory directory;
    ServerOptions options = testServerOptions(directory.path());
    options.webRoot = directory.path() / "no-such-dir";
    Server server(options, scriptedRunBackend());
    EXPECT_THROW(server.start(), ServerError);
}

}  // namespace
}  // namespace graincal::service::testing
