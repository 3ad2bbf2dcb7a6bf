// Malformed and hostile requests: each gets the right 4xx with a JSON error, the server keeps
// answering, and the database is exactly as it was (schema, every run row, every curve row).

#include <gtest/gtest.h>

#include "server_test_support.hpp"

namespace graincal::service::testing {
namespace {

constexpr const char* kToken = "correct-horse-battery-staple";

struct HostileCase {
    std::string name;
    std::string request;  // the raw bytes sent
    int expectedStatus;
    bool tokenServer = false;  // sent to the server started with kToken
};

// gtest prints a failing case's parameter; the name says which one it is.
void PrintTo(const HostileCase& hostile, std::ostream* stream) {
    *stream << hostile.name;
}

std::string post(const std::string& target, const std::string& body,
                 const std::string& contentType = "application/json",
                 std::vector<std::string> headers = {}) {
    if (!contentType.empty()) headers.push_back("Content-Type: " + contentType);
    return buildRequest("POST", target, body, headers);
}

std::string getRequest(const std::string& target) {
    return buildRequest("GET", target);
}

std::string nested(int depth) {
    return std::string(depth, '[') + std::string(depth, ']');
}

// A body in HTTP/1.1 chunked framing, 64 KiB a chunk.
std::string chunkedPost(const std::string& body) {
    std::string request =
        "POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n"
        "Content-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n";
    constexpr std::size_t chunk = 1 << 16;
    for (std::size_t start = 0; start < body.size(); start += chunk) {
        const std::string piece = body.substr(start, chunk);
        char size[32];
        std::snprintf(size, sizeof size, "%zx\r\n", piece.size());
        request += size + piece + "\r\n";
    }
    return request + "0\r\n\r\n";
}

std::vector<HostileCase> hostileCases() {
    const std::string valid = R"({"test": "triaxial"})";
    const std::string bearer = std::string("Authorization: Bearer ") + kToken;
    return {
        // Bodies that are not JSON objects.
        {"TruncatedJson", post("/api/runs", "{"), 400},
        {"MissingValue", post("/api/runs", R"({"test": })"), 400},
        {"EmptyBody", post("/api/runs", ""), 400},
        {"ArrayBody", post("/api/runs", "[1, 2, 3]"), 400},
        {"StringBody", post("/api/runs", R"("triaxial")"), 400},
        {"NumberBody", post("/api/runs", "42"), 400},
        {"NullBody", post("/api/runs", "null"), 400},
        {"TrailingGarbage", post("/api/runs", valid + " trailing"), 400},
        {"TrailingComma", post("/api/runs", R"({"test": "triaxial",})"), 400},
        {"SingleQuotes", post("/api/runs", "{'test': 'triaxial'}"), 400},
        {"InvalidUtf8", post("/api/runs", "{\"test\": \"tri\xff\xfe\"}"), 400},
        {"NumberOverflow", post("/api/runs", R"({"test": "triaxial", "steps": 1e400})"), 400},
        {"DeepObjectNesting", post("/api/runs", R"({"a":)" + nested(40) + "}"), 400},
        {"DeepArrayBomb", post("/api/runs", nested(200000)), 400},
        {"BodyOverOneMebibyte",
         post("/api/runs", R"({"label": ")" + std::string(2 << 20, 'x') + R"("})"), 413},
        {"ChunkedBody", chunkedPost(valid), 411},
        {"ChunkedBodyOverTheLimit",
         chunkedPost(R"({"test": "triaxial", "label": ")" + std::string(3 << 20, 'x') + R"("})"),
         411},
        {"ContentLengthNotANumber",
         "POST /api/runs HTTP/1.1\r\nHost: 127.0.0.1\r\nConnection: close\r\n"
         "Content-Type: application/json\r\nContent-Length: abc\r\n\r\n" +
             valid,
         400},
        // Wrong media types.
        {"TextPlainBody", post("/api/runs", valid, "text/plain"), 415},
        {"NoContentType", post("/api/runs", valid, ""), 415},
        {"FormEncodedBody", post("/api/runs", "test=triaxial", "application/x-www-form-urlencoded"),
         415},
        // Objects the laboratory refuses.
        {"EmptyObject", post("/api/runs", "{}"), 400},
        {"TestIsANumber", post("/api/runs", R"({"test": 5})"), 400},
        {"StepsIsAString", post("/api/runs", R"({"test": "triaxial", "steps": "many"})"), 400},
        {"StepsNegative", post("/api/runs", R"({"test": "triaxial", "steps": -1})"), 400},
        {"StepsHuge", post("/api/runs", R"({"test": "triaxial", "steps": 1000000000000})"), 400},
        {"UnknownField", post("/api/runs", R"({"test": "triaxial", "E_GPa": 70})"), 400},
        {"SqlInTestField", post("/api/runs", R"({"test": "triaxial'; DROP TABLE runs; --"})"), 400},
        {"SqlAsFieldName", post("/api/runs", R"({"test": "triaxial", "1=1; --": 1})"), 400},
        {"QueryOnSubmission", post("/api/runs?force=1", valid), 400},
        // Unknown routes and wrong methods.
        {"UnknownApiRoute", getRequest("/api/nothing"), 404},
        {"ApiRootIsNoRoute", getRequest("/api"), 404},
        {"TrailingSlashRoute", getRequest("/api/runs/"), 404},
        {"RunIdNotANumber", getRequest("/api/runs/abc"), 404},
        {"RunIdZero", getRequest("/api/runs/0"), 404},
        {"RunIdNegative", getRequest("/api/runs/-1"), 404},
        {"RunIdOverflows", getRequest("/api/runs/99999999999999999999"), 404},
        {"RunIdWithSql", getRequest("/api/runs/1%20OR%201=1"), 404},
        {"RunIdUnknown", getRequest("/api/runs/999999"), 404},
        {"DeleteUnknownRun", buildRequest("DELETE", "/api/runs/999999"), 404},
        {"PutOnRuns", buildRequest("PUT", "/api/runs", valid, {"Content-Type: application/json"}),
         405},
        {"PatchOnRun", buildRequest("PATCH", "/api/runs/1", valid), 405},
        {"DeleteAllRuns", buildRequest("DELETE", "/api/runs"), 405},
        {"PostOnHealth", post("/api/health", valid), 405},
        {"OptionsOnRuns", buildRequest("OPTIONS", "/api/runs"), 405},
        {"PostOnThePage", post("/index.html", valid), 405},
        {"UnknownMethod", buildRequest("BREW", "/api/runs"), 400},
        {"NotHttp", "hello\r\n\r\n", 400},
        {"UriTooLong", getRequest("/api/runs/" + std::string(10000, '1')), 414},
        // Query parameters.
        {"NegativeLimit", getRequest("/api/runs?limit=-1"), 400},
        {"HugeLimit", getRequest("/api/runs?limit=100000"), 400},
        {"NegativeOffset", getRequest("/api/runs?offset=-5"), 400},
        {"OverflowingOffset", getRequest("/api/runs?offset=99999999999999999999999"), 400},
        {"LimitNotANumber", getRequest("/api/runs?limit=abc"), 400},
        {"LimitInExponentForm", getRequest("/api/runs?limit=1e3"), 400},
        {"EmptyLimit", getRequest("/api/runs?limit="), 400},
        {"UnknownStatus", getRequest("/api/runs?status=bogus"), 400},
        {"SqlInStatus", getRequest("/api/runs?status=ok'%20OR%20'1'='1"), 400},
        {"SqlInKind", getRequest("/api/runs?kind=triaxial'%3B%20DROP%20TABLE%20runs%3B--"), 400},
        {"RepeatedLimit", getRequest("/api/runs?limit=1&limit=2"), 400},
        {"UnknownParameter", getRequest("/api/runs?sort=id"), 400},
        {"ParameterOnHealth", getRequest("/api/health?verbose=1"), 400},
        // Leaving the web root.
        {"DotDotTraversal", getRequest("/../../etc/passwd"), 400},
        {"EncodedDotDot", getRequest("/%2e%2e/%2e%2e/etc/passwd"), 400},
        {"EncodedSlashes", getRequest("/..%2f..%2fetc%2fpasswd"), 400},
        {"EncodedBackslashes", getRequest("/%2e%2e%5c%2e%2e%5cetc%5cpasswd"), 400},
        {"TraversalAfterADirectory", getRequest("/sub/../../outside.txt"), 400},
        {"NulInPath", getRequest("/index.html%00.png"), 400},
        {"DoubleEncodedDotDot", getRequest("/%252e%252e/%252e%252e/etc/passwd"), 404},
        {"HiddenFile", getRequest("/.secret"), 404},
        {"SymlinkToAFileOutside", getRequest("/escape.txt"), 404},
        {"SymlinkToADirectoryOutside", getRequest("/outside/outside.txt"), 404},
        {"MissingFile", getRequest("/missing.html"), 404},
        // DNS rebinding: a loopback server answers only loopback names.
        {"ForeignHostHeader",
         "GET /api/runs HTTP/1.1\r\nHost: attacker.example\r\nConnection: close\r\n\r\n", 403},
        {"ForeignHostWithLoopbackPort",
         "POST /api/runs HTTP/1.1\r\nHost: attacker.example:8080\r\nConnection: close\r\n"
         "Content-Type: application/json\r\nContent-Length: " +
             std::to_string(valid.size()) + "\r\n\r\n" + valid,
         403},
        {"LoopbackLookalikeHost",
         "GET /api/health HTTP/1.1\r\nHost: 127.0.0.1.attacker.example\r\nConnection: "
         "close\r\n\r\n",
         403},
        // The token.
        {"PostWithoutToken", post("/api/runs", valid), 401, true},
        {"PostWithWrongToken",
         post("/api/runs", valid, "application/json", {"Authorization: Bearer wrong"}), 401, true},
        {"PostWithTokenPrefix",
         post("/api/runs", valid, "application/json",
              {std::string("Authorization: Bearer ") + std::string(kToken).substr(0, 10)}),
         401, true},
        {"PostWithLongerToken", post("/api/runs", valid, "application/json", {bearer + "x"}), 401,
         true},
        {"PostWithBasicScheme",
         post("/api/runs", valid, "application/json",
              {"Authorization: Basic Y29ycmVjdC1ob3JzZS1iYXR0ZXJ5LXN0YXBsZQ=="}),
         401, true},
        {"PostWithTwoAuthorizations",
         post("/api/runs", valid, "application/json", {bearer, "Authorization: Bearer wrong"}), 401,
         true},
        {"DeleteWithoutToken", buildRequest("DELETE", "/api/runs/1"), 401, true},
        {"TokenInQueryIsNotEnough", post(std::string("/api/runs?token=") + kToken, valid), 401,
         true},
        {"BadBodyWithTokenIsStillChecked", post("/api/runs", "{", "application/json", {bearer}),
         400, true},
    };
}

class HostileRequest : public ::testing::TestWithParam<HostileCase> {
  protected:
    static void SetUpTestSuite() {
        directory_ = new TemporaryDirectory();
        ServerOptions open = testServerOptions(directory_->path() / "open");
        open.webRoot = makeWebRoot(directory_->path());
        openServer_ = new ServerUnderTest(open);
        ServerOptions guarded = testServerOptions(directory_->path() / "guarded");
        guarded.token = kToken;
        tokenServer_ = new ServerUnderTest(guarded);
        // Finished runs in both, so that there are rows to leave alone.
        for (ServerUnderTest* server : {openServer_, tokenServer_}) {
            for (const char* test : {"triaxial", "oedometer"}) {
                const Reply reply =
                    postJson(server->port(), "/api/runs",
                             nlohmann::json{{"test", test}, {"steps", 1}, {"step_ms", 0}}.dump(),
                             {std::string("Authorization: Bearer ") + kToken});
                waitForRunStatus(server->port(), reply.json()["id"], {"ok"});
            }
        }
    }
    static void TearDownTestSuite() {
        delete tokenServer_;
        delete openServer_;
        delete directory_;
    }

    static TemporaryDirectory* directory_;
    static ServerUnderTest* openServer_;
    static ServerUnderTest* tokenServer_;
};

TemporaryDirectory* HostileRequest::directory_ = nullptr;
ServerUnderTest* HostileRequest::openServer_ = nullptr;
ServerUnderTest* HostileRequest::tokenServer_ = nullptr;

TEST_P(HostileRequest, GetsItsStatusAndChangesNothing) {
    const HostileCase& hostile = GetParam();
    ServerUnderTest& server = hostile.tokenServer ? *tokenServer_ : *openServer_;
    const std::filesystem::path database = server.server().options().databasePath;
    const std::vector<std::string> before = databaseSnapshot(database);

    const Reply reply = sendRaw(server.port(), hostile.request);
    EXPECT_EQ(reply.status, hostile.expectedStatus) << reply.body;
    const nlohmann::json error = reply.json();
    ASSERT_TRUE(error.is_object()) << reply.body;
    EXPECT_TRUE(error["error"].is_string()) << reply.body;
    if (reply.status == 401) {
        EXPECT_EQ(reply.header("www-authenticate"), "Bearer realm=\"graincal\"");
    }
    if (reply.status == 405) {
        EXPECT_FALSE(reply.header("allow").empty());
    }

    EXPECT_EQ(get(server.port(), "/api/health").status, 200);
    EXPECT_EQ(databaseSnapshot(database), before);
}

INSTANTIATE_TEST_SUITE_P(Server, HostileRequest, ::testing::ValuesIn(hostileCases()),
                         [](const ::testing::TestParamInfo<HostileCase>& info) {
                             return info.param.name;
                         });

TEST(HostileFields, SqlInAFreeTextFieldIsStoredVerbatimAndHarmless) {
    TemporaryDirectory directory;
    ServerUnderTest server(testServerOptions(directory.path()));
    const std::string label = "x'); DROP TABLE runs; --";
    const Reply accepted = postJson(server.port(), "/api/runs",
                                    nlohmann::json{{"test", "triaxial"}, {"label", label}}.dump());
    ASSERT_EQ(accepted.status, 202);
    const nlohmann::json run = waitForRunStatus(server.port(), accepted.json()["id"], {"ok"});
    EXPECT_EQ(run["spec"]["label"], label);
    EXPECT_EQ(run["result"]["label"], label);
    EXPECT_EQ(get(server.port(), "/api/runs").json()["total"], 1);
}

}  // namespace
}  // namespace graincal::service::testing
