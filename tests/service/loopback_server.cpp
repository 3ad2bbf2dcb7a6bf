#include "loopback_server.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <stdexcept>
#include <thread>

namespace graincal::service::testing {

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
    : calls_(calls),
      server_(std::move(options), scriptedRunBackend(calls)),
      port_(server_.start()) {}

RunStatusPoll pollRunStatus(int port, std::int64_t runId, const std::set<std::string>& statuses,
                            std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    RunStatusPoll poll;
    while (std::chrono::steady_clock::now() < deadline) {
        poll.run = get(port, "/api/runs/" + std::to_string(runId)).json();
        if (poll.run.is_object() && poll.run.contains("status") &&
            statuses.contains(poll.run["status"])) {
            poll.reached = true;
            return poll;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return poll;
}

}  // namespace graincal::service::testing
