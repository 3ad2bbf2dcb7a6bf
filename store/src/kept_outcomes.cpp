#include "kept_outcomes.hpp"

#include <nlohmann/json.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <system_error>

#include "curve_encoding.hpp"

namespace graincal::db {
namespace {

// The samples travel as hex of their stored bytes, so a kept curve is bit for bit the one the
// database would have held (a JSON number would turn NaN into null and round some doubles).
std::string toHex(std::string_view bytes) {
    static constexpr char kDigits[] = "0123456789abcdef";
    std::string hex;
    hex.reserve(bytes.size() * 2);
    for (const unsigned char byte : bytes) {
        hex.push_back(kDigits[byte >> 4]);
        hex.push_back(kDigits[byte & 0xf]);
    }
    return hex;
}

std::string fromHex(std::string_view hex) {
    if (hex.size() % 2 != 0) throw StoreError("odd hex length in the spill file");
    const auto digit = [](char c) -> int {
        if (c >= '0' && c <= '9') return c - '0';
        if (c >= 'a' && c <= 'f') return c - 'a' + 10;
        throw StoreError("not a hex digit in the spill file");
    };
    std::string bytes(hex.size() / 2, '\0');
    for (std::size_t index = 0; index < bytes.size(); ++index) {
        bytes[index] = static_cast<char>(digit(hex[2 * index]) * 16 + digit(hex[2 * index + 1]));
    }
    return bytes;
}

template <class Value>
nlohmann::json optionalJson(const std::optional<Value>& value) {
    return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

template <class Value>
std::optional<Value> optionalFrom(const nlohmann::json& json) {
    if (json.is_null()) return std::nullopt;
    return json.get<Value>();
}

std::string toLine(std::int64_t runId, const KeptOutcome& kept) {
    nlohmann::json curves = nlohmann::json::array();
    for (const Curve& curve : kept.outcome.curves) {
        curves.push_back({{"name", curve.name},
                          {"columns", curve.columns},
                          {"samples_hex", toHex(encodeSamples(curve.values))}});
    }
    const nlohmann::json line = {
        {"run_id", runId},
        {"status", statusName(kept.outcome.status)},
        {"result", optionalJson(kept.outcome.resultJson)},
        {"reason", optionalJson(kept.outcome.failureReason)},
        {"wall_seconds", optionalJson(kept.outcome.wallSeconds)},
        {"finished_at_ms", kept.finishedAtMs},
        {"curves", curves},
    };
    return line.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::pair<std::int64_t, KeptOutcome> fromLine(const std::string& text) {
    const nlohmann::json line = nlohmann::json::parse(text);
    KeptOutcome kept;
    const auto status = parseJobStatus(line.at("status").get<std::string>());
    if (!status || !isFinished(*status)) throw StoreError("not a finished status");
    kept.outcome.status = *status;
    kept.outcome.resultJson = optionalFrom<std::string>(line.at("result"));
    kept.outcome.failureReason = optionalFrom<std::string>(line.at("reason"));
    kept.outcome.wallSeconds = optionalFrom<double>(line.at("wall_seconds"));
    kept.finishedAtMs = line.at("finished_at_ms").get<std::int64_t>();
    for (const nlohmann::json& curve : line.at("curves")) {
        kept.outcome.curves.push_back(
            {curve.at("name").get<std::string>(),
             curve.at("columns").get<std::vector<std::string>>(),
             decodeSamples(fromHex(curve.at("samples_hex").get<std::string>()))});
    }
    return {line.at("run_id").get<std::int64_t>(), std::move(kept)};
}

}  // namespace

KeptOutcomes::KeptOutcomes(std::filesystem::path spillFile) : spillFile_(std::move(spillFile)) {}

void KeptOutcomes::load() {
    std::ifstream in(spillFile_);
    if (!in) return;
    std::lock_guard lock(mutex_);
    std::string text;
    while (std::getline(in, text)) {
        try {
            auto [runId, kept] = fromLine(text);
            kept_[runId] = std::move(kept);  // a later line for the same run is the newer one
        } catch (const std::exception&) {
            // A torn line: the disk filled while it was written. Its outcome was also kept in
            // that process's memory only, and its run is re-queued like any interrupted one.
        }
    }
}

bool KeptOutcomes::append(std::int64_t runId, const KeptOutcome& kept) {
    const std::string line = toLine(runId, kept);
    const int file = ::open(spillFile_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (file < 0) return false;
    std::size_t written = 0;
    while (written < line.size()) {
        const ssize_t wrote = ::write(file, line.data() + written, line.size() - written);
        if (wrote < 0 && errno == EINTR) continue;
        if (wrote <= 0) break;
        written += static_cast<std::size_t>(wrote);
    }
    const bool whole = written == line.size() && ::fsync(file) == 0;
    ::close(file);
    return whole;
}

bool KeptOutcomes::keep(std::int64_t runId, const KeptOutcome& kept) {
    std::lock_guard lock(mutex_);
    kept_[runId] = kept;
    return append(runId, kept);
}

std::optional<StoreError> KeptOutcomes::commit(sqlite::Connection& writer) {
    std::lock_guard lock(mutex_);
    if (kept_.empty()) return std::nullopt;
    for (auto entry = kept_.begin(); entry != kept_.end();) {
        try {
            sqlite::Transaction transaction(writer, sqlite::Transaction::Mode::write);
            finishRunIn(writer, entry->first, entry->second.outcome, entry->second.finishedAtMs,
                        true);
            transaction.commit();
        } catch (const StoreError& error) {
            if (conditionOf(error.sqliteCode()) != StoreCondition::ok) {
                return StoreError("recording the kept outcome of run " +
                                      std::to_string(entry->first) + ": " + error.what(),
                                  error.sqliteCode());
            }
            // The run is already finished or gone: a stale line, nothing left to record.
        }
        entry = kept_.erase(entry);
    }
    std::error_code ignored;
    std::filesystem::remove(spillFile_, ignored);
    return std::nullopt;
}

std::map<std::int64_t, KeptOutcome> KeptOutcomes::snapshot() const {
    std::lock_guard lock(mutex_);
    return kept_;
}

void KeptOutcomes::overlay(RunRecord& run, const std::map<std::int64_t, KeptOutcome>& snapshot) {
    const auto found = snapshot.find(run.id);
    if (found == snapshot.end() || isFinished(run.status)) return;
    const KeptOutcome& kept = found->second;
    run.status = kept.outcome.status;
    run.resultJson = kept.outcome.resultJson;
    run.failureReason = kept.outcome.failureReason;
    run.wallSeconds = kept.outcome.wallSeconds;
    run.finishedAtMs = kept.finishedAtMs;
    if (kept.outcome.status == JobStatus::ok) run.progress = 100;
    run.outcomeRecorded = false;
}

std::optional<std::vector<Curve>> KeptOutcomes::curves(std::int64_t runId) const {
    std::lock_guard lock(mutex_);
    const auto found = kept_.find(runId);
    if (found == kept_.end()) return std::nullopt;
    return found->second.outcome.curves;
}

std::int64_t KeptOutcomes::size() const {
    std::lock_guard lock(mutex_);
    return static_cast<std::int64_t>(kept_.size());
}

}  // namespace graincal::db
