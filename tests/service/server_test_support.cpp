#include "server_test_support.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sqlite3.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <thread>

namespace graincal::server::testing {

std::vector<char*> argumentVector(std::vector<std::string>& arguments) {
    std::vector<char*> argv;
    for (std::string& argument : arguments)
        argv.push_back(argument.data());
    argv.push_back(nullptr);
    return argv;
}

int waitForExit(pid_t pid, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
        int status = 0;
        if (waitpid(pid, &status, WNOHANG) == pid) {
            return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    return -1;
}

TemporaryDirectory::TemporaryDirectory() {
    std::string pattern = (std::filesystem::temp_directory_path() / "graincal-server-XXXXXX");
    if (!mkdtemp(pattern.data())) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
}

TemporaryDirectory::~TemporaryDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
}

nlohmann::json Reply::json() const {
    return nlohmann::json::parse(body, nullptr, false);
}

std::string Reply::header(const std::string& lowerCaseName) const {
    const auto found = headers.find(lowerCaseName);
    return found == headers.end() ? "" : found->second;
}

namespace {

Reply parseReply(const std::string& raw) {
    Reply reply;
    const std::size_t headerEnd = raw.find("\r\n\r\n");
    if (!raw.starts_with("HTTP/1.1 ") || headerEnd == std::string::npos) return reply;
    reply.status = std::atoi(raw.c_str() + 9);
    std::size_t lineStart = raw.find("\r\n") + 2;
    while (lineStart < headerEnd) {
        const std::size_t lineEnd = raw.find("\r\n", lineStart);
        const std::string line = raw.substr(lineStart, lineEnd - lineStart);
        const std::size_t colon = line.find(':');
        if (colon != std::string::npos) {
            std::string name = line.substr(0, colon);
            std::ranges::transform(name, name.begin(),
                                   [](unsigned char c) { return std::tolower(c); });
            reply.headers[name] = line.substr(line.find_first_not_of(' ', colon + 1));
        }
        lineStart = lineEnd + 2;
    }
    reply.body = raw.substr(headerEnd + 4);
    return reply;
}

bool answerComplete(const std::string& raw, bool head) {
    const std::size_t headerEnd = raw.find("\r\n\r\n");
    if (headerEnd == std::string::npos) return false;
    if (head) return true;
    const Reply reply = parseReply(raw);
    const std::string length = reply.header("content-length");
    return !length.empty() && raw.size() - (headerEnd + 4) >= std::stoul(length);
}

}  // namespace

Reply sendRaw(int port, const std::string& bytes) {
    const int socketFd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (socketFd < 0) return {};
    timeval timeout{.tv_sec = 20, .tv_usec = 0};
    setsockopt(socketFd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    setsockopt(socketFd, SOL_SOCKET, SO_SNDTIMEO, &timeout, sizeof timeout);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    std::string raw;
    if (::connect(socketFd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
        std::size_t sent = 0;
        while (sent < bytes.size()) {
            const ssize_t written =
                ::send(socketFd, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
            if (written <= 0) break;
            sent += static_cast<std::size_t>(written);
        }
        // Read until the answer is complete: a server keeps a connection whose request it
        // could not parse open for the next one, so waiting for it to close would take seconds.
        const bool head = bytes.starts_with("HEAD ");
        char buffer[16384];
        while (!answerComplete(raw, head)) {
            const ssize_t received = ::recv(socketFd, buffer, sizeof buffer, 0);
            if (received <= 0) break;
            raw.append(buffer, static_cast<std::size_t>(received));
        }
    }
    ::close(socketFd);
    return parseReply(raw);
}

std::string buildRequest(const std::string& method, const std::string& target,
                         const std::string& body, const std::vector<std::string>& headerLines) {
    std::string request =
        method + " " + target + " HTTP/1.1\r\nHost: 127.0.0.1\r\n" + "Connection: close\r\n";
    for (const std::string& line : headerLines)
        request += line + "\r\n";
    if (!body.empty() || method == "POST") {
        request += "Content-Length: " + std::to_string(body.size()) + "\r\n";
    }
    return request + "\r\n" + body;
}

Reply get(int port, const std::string& target) {
    return sendRaw(port, buildRequest("GET", target));
}

Reply postJson(int port, const std::string& target, const std::string& body,
               const std::vector<std::string>& headerLines) {
    std::vector<std::string> lines = headerLines;
    lines.push_back("Content-Type: application/json");
    return sendRaw(port, buildRequest("POST", target, body, lines));
}

Reply deleteRequest(int port, const std::string& target,
                    const std::vector<std::string>& headerLines) {
    return sendRaw(port, buildRequest("DELETE", target, "", headerLines));
}

std::filesystem::path makeWebRoot(const std::filesystem::path& directory) {
    const std::filesystem::path root = directory / "web";
    std::filesystem::create_directories(root / "sub");
    const auto write = [](const std::filesystem::path& file, const std::string& text) {
        std::ofstream(file, std::ios::binary) << text;
    };
    write(root / "index.html", "<!doctype html><title>graincal</title>");
    write(root / "app.js", "console.log('graincal');");
    write(root / "style.css", "body { margin: 0; }");
    write(root / "logo.svg", "<svg xmlns='http://www.w3.org/2000/svg'/>");
    write(root / "sub" / "index.html", "<p>sub</p>");
    write(root / ".secret", "token=hunter2");
    write(directory / "outside.txt", "outside the web root");
    std::filesystem::create_symlink(directory / "outside.txt", root / "escape.txt");
    std::filesystem::create_directory_symlink(directory, root / "outside");
    return root;
}

void RunHold::release() const {
    std::ofstream file(path_);
    if (!file) throw std::runtime_error("cannot create " + path_.string());
}

ServerOptions testServerOptions(const std::filesystem::path& directory) {
    ServerOptions options;
    options.host = "127.0.0.1";
    options.port = 0;
    options.databasePath = directory / "graincal.sqlite";
    options.workers = 1;
    options.progressInterval = std::chrono::milliseconds(20);
    options.shutdownGrace = std::chrono::milliseconds(0);
    return options;
}

ServerUnderTest::ServerUnderTest(ServerOptions options, std::shared_ptr<LabCalls> calls)
    : calls_(calls), server_(std::move(options), testLaboratory(calls)), port_(server_.start()) {}

nlohmann::json waitForRunStatus(int port, std::int64_t runId, const std::set<std::string>& statuses,
                                std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    nlohmann::json run;
    while (std::chrono::steady_clock::now() < deadline) {
        run = get(port, "/api/runs/" + std::to_string(runId)).json();
        if (run.is_object() && run.contains("status") && statuses.contains(run["status"])) {
            return run;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    ADD_FAILURE() << "run " << runId << " did not reach the expected status; last: " << run;
    return run;
}

std::vector<std::string> queryRows(const std::filesystem::path& database, const std::string& sql) {
    sqlite3* handle = nullptr;
    if (sqlite3_open_v2(database.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        sqlite3_close(handle);
        throw std::runtime_error("cannot open " + database.string());
    }
    sqlite3_busy_timeout(handle, 5000);
    std::vector<std::string> rows;
    char* error = nullptr;
    const auto collect = [](void* context, int columns, char** values, char**) {
        std::string row;
        // Appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + string.
        for (int column = 0; column < columns; ++column) {
            if (column) row += '|';
            row += values[column] ? values[column] : "NULL";
        }
        static_cast<std::vector<std::string>*>(context)->push_back(row);
        return 0;
    };
    const int resultCode = sqlite3_exec(handle, sql.c_str(), collect, &rows, &error);
    const std::string message = error ? error : "";
    sqlite3_free(error);
    sqlite3_close(handle);
    if (resultCode != SQLITE_OK) throw std::runtime_error(sql + ": " + message);
    return rows;
}

std::vector<std::string> databaseSnapshot(const std::filesystem::path& database) {
    static constexpr const char* kContents[] = {
        "SELECT * FROM runs ORDER BY id",
        "SELECT run_id, position, name FROM run_curves ORDER BY run_id",
        "SELECT * FROM sweeps ORDER BY id",
        "SELECT * FROM sweep_runs ORDER BY sweep_id, position",
        "SELECT * FROM correlations ORDER BY id",
        "SELECT * FROM calibrations ORDER BY id",
    };
    std::vector<std::string> snapshot = queryRows(database, "SELECT sql FROM sqlite_master");
    for (const char* sql : kContents) {
        const std::vector<std::string> rows = queryRows(database, sql);
        snapshot.insert(snapshot.end(), rows.begin(), rows.end());
    }
    return snapshot;
}

}  // namespace graincal::server::testing
