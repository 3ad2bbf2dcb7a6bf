// Who may change things: off loopback the server refuses to start without a token; with a
// token, changes need it and reads do not. (Requests without it are in hostile_requests_test.)

#include <gtest/gtest.h>

#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

TEST(Access, BindingBeyondLoopbackWithoutATokenIsRefused) {
    TemporaryDirectory directory;
    for (const char* host : {"0.0.0.0", "::", "192.168.1.20"}) {
        ServerOptions options = testServerOptions(directory.path());
        options.host = host;
        Server server(options, scriptedRunBackend());
        try {
            server.start();
            ADD_FAILURE() << host << " started without a token";
        } catch (const ServerError& error) {
            EXPECT_NE(std::string(error.what()).find("token"), std::string::npos) << error.what();
        }
    }
    EXPECT_FALSE(std::filesystem::exists(directory.path() / "graincal.sqlite"));
}

TEST(Access, LoopbackNamesStartWithoutAToken) {
    TemporaryDirectory directory;
    for (const char* host : {"localhost", "127.0.0.1"}) {
        ServerOptions options = testServerOptions(directory.path());
        options.host = host;
        ServerUnderTest server(options);
        EXPECT_EQ(get(server.port(), "/api/health").status, 200) << host;
    }
}

TEST(Access, LoopbackNamesInTheHostHeaderAreAnswered) {
    TemporaryDirectory directory;
    ServerUnderTest server(testServerOptions(directory.path()));
    const std::string port = std::to_string(server.port());
    for (const std::string& host :
         {"localhost:" + port, "127.0.0.1:" + port, "[::1]:" + port, std::string("localhost")}) {
        const Reply reply = sendRaw(server.port(), "GET /api/health HTTP/1.1\r\nHost: " + host +
                                                       "\r\nConnection: close\r\n\r\n");
        EXPECT_EQ(reply.status, 200) << host;
    }
}

TEST(Access, WithATokenChangesNeedItAndReadsDoNot) {
    TemporaryDirectory directory;
    ServerOptions options = testServerOptions(directory.path());
    options.token = "s3cret";
    ServerUnderTest server(options);
    const std::string spec = R"({"test": "triaxial"})";

    EXPECT_EQ(postJson(server.port(), "/api/runs", spec).status, 401);
    const Reply accepted =
        postJson(server.port(), "/api/runs", spec, {"Authorization: Bearer s3cret"});
    ASSERT_EQ(accepted.status, 202) << accepted.body;
    const std::string run = "/api/runs/" + accepted.json()["id"].dump();
    waitForRunStatus(server.port(), accepted.json()["id"], {"ok"});
    EXPECT_EQ(get(server.port(), run).status, 200);
    EXPECT_EQ(get(server.port(), "/api/runs").status, 200);
    EXPECT_EQ(deleteRequest(server.port(), run).status, 401);
    EXPECT_EQ(deleteRequest(server.port(), run, {"Authorization: bearer s3cret"}).status, 409);
}

TEST(Access, AnEmptyTokenIsRefused) {
    TemporaryDirectory directory;
    ServerOptions options = testServerOptions(directory.path());
    options.token = "";
    Server server(options, scriptedRunBackend());
    EXPECT_THROW(server.start(), ServerError);
}

}  // namespace
}  // namespace graincal::service::testing
