#pragma once
// Folder map — store/, the SQLite store: schema, migrations, typed queries, the run cache and the
// job records. It includes no other graincal folder (what it keeps arrives as JSON text and
// hashes), so lab/, calibration/ and service/ can all use it. This header is all of its API.
//
// The graincal store: every packing, run, sweep, fitted correlation and calibration lives in one
// SQLite file, so a virtual laboratory test that costs minutes is computed once and afterwards
// answered from the cache.
//
// Concurrency. A Store is shared by HTTP handler threads and worker threads. It owns one writer
// connection, guarded by a mutex, through which every write goes inside `BEGIN IMMEDIATE`, and a
// small pool of reader connections that serve reads concurrently (WAL lets readers run beside
// the writer and see the last committed state). Serialising writes in-process keeps claims and
// deduplication exact without retry loops; `BEGIN IMMEDIATE` plus the busy timeout keeps them
// exact even if a second process opens the same file. Writes are short (runs take minutes,
// their bookkeeping microseconds), so one writer is not a bottleneck.
//
// Conventions. Timestamps are unix milliseconds (UTC). JSON fields are std::string holding the
// caller's text, stored and returned verbatim; the database only checks they are valid JSON.
// Nullable columns are std::optional. Every failure throws StoreError naming what was being done
// and quoting SQLite's message. Nothing is ever deleted.

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace graincal::db {

// sqliteCode is SQLite's extended result code when SQLite refused (SQLITE_FULL = 13, ...) and 0
// when the store itself refused (a wrong transition, a bad argument): what the service answers
// with (507, 503, 500) is decided on the code, never on the wording.
class StoreError : public std::runtime_error {
  public:
    explicit StoreError(const std::string& message, int sqliteCode = 0)
        : std::runtime_error(message), sqliteCode_(sqliteCode) {}
    int sqliteCode() const { return sqliteCode_; }

  private:
    int sqliteCode_;
};

// The file was written by a newer graincal (its schema version is past the newest migration
// this one knows): opening it would misread it, so it is refused untouched.
class NewerSchemaError : public StoreError {
  public:
    using StoreError::StoreError;
};

// What the store's last write met: ok, or why it cannot write now. full: the disk or the file's
// size limit (SQLITE_FULL); read_only: the file or its folder refuses writes (SQLITE_READONLY,
// SQLITE_CANTOPEN); busy: another connection kept the write lock past the retries
// (SQLITE_BUSY, SQLITE_LOCKED); io_error: the disk failed a read or write (SQLITE_IOERR);
// corrupt: the file is damaged (SQLITE_CORRUPT, SQLITE_NOTADB).
enum class StoreCondition { ok, full, readOnly, busy, ioError, corrupt };
std::string_view conditionName(StoreCondition condition);
// The condition an SQLite result code means; ok for codes that say nothing about the file
// (a constraint, a misuse), which leave the store able to write.
StoreCondition conditionOf(int sqliteCode);

// The life cycle shared by runs, sweeps and calibrations.
enum class JobStatus { queued, running, ok, failed, cancelled };
std::string_view statusName(JobStatus status);
std::optional<JobStatus> parseJobStatus(std::string_view name);
bool isFinished(JobStatus status);

// 64-bit FNV-1a of the canonical spec text as 16 lowercase hex digits. It only narrows the cache
// lookup; equality is always decided on the full text, so a collision never returns a wrong run.
std::string hashSpec(std::string_view canonicalSpec);
using SpecHasher = std::function<std::string(std::string_view canonicalSpec)>;

inline constexpr std::string_view kDefaultDatabasePath = "data/graincal.sqlite";

struct StoreOptions {
    std::chrono::milliseconds busyTimeout{5000};
    // How long a write that found the file locked by another connection (SQLITE_BUSY after the
    // busy timeout) is tried again before its caller is told: a CLI sweep or an operator's
    // `sqlite3` holding the lock for seconds delays writes instead of failing them.
    std::chrono::milliseconds busyRetryBudget{30000};
    int readerConnections = 4;
    SpecHasher specHasher = hashSpec;  // replaceable so tests can force hash collisions
    // PRAGMA quick_check before anything is written: a damaged file is refused (StoreError with
    // SQLITE_CORRUPT) instead of being migrated. It reads the whole file once.
    bool checkOnOpen = true;
};

struct Paging {
    std::int64_t limit = 50;
    std::int64_t offset = 0;
};

template <class Record>
struct Page {
    std::vector<Record> items;
    std::int64_t total = 0;  // rows matching the filter, ignoring paging
};

// A sampled curve, e.g. columns {"axial_strain", "deviator_stress_kPa"}; values are row-major,
// so values.size() is a multiple of columns.size().
struct Curve {
    std::string name;
    std::vector<std::string> columns;
    std::vector<double> values;
};

// What makes a run; specJson must already be canonical (sorted keys, defaults filled in, units
// normalised) because the cache matches it character for character. A finished run is served
// from the cache only under both versions it was made with: the engine's (the curves) and the
// interpretation's (what is read from them).
struct RunRequest {
    std::string specJson;
    std::string engineVersion;
    std::string kind;  // the virtual test: "packing", "oedometer", "biaxial", "triaxial", ...
    std::string interpretationVersion;
    // False for a spec whose result depends on more than its text (one that reads a packing
    // file, which may have changed since): never answered from the cache nor joined to a run.
    bool reusable = true;
};

struct RunRecord {
    std::int64_t id = 0;
    std::string specJson;
    std::string specHash;
    std::string engineVersion;
    std::string interpretationVersion;  // "0" for runs stored before results recorded one
    std::string kind;
    JobStatus status = JobStatus::queued;
    double progress = 0;  // percent, 0-100
    std::string phase;    // short text such as "compressing"
    bool cancelRequested = false;
    std::int64_t attempts = 0;  // times claimed; above 1 means it was re-queued after a crash
    std::int64_t createdAtMs = 0;
    std::optional<std::int64_t> startedAtMs;
    std::optional<std::int64_t> finishedAtMs;
    std::optional<double> wallSeconds;
    std::optional<std::string> resultJson;
    std::optional<std::string> failureReason;
    // Why the run went back to the queue the last time it did (the process running it stopped).
    std::optional<std::string> requeueReason;
    // False while the run's outcome is finished but kept outside the database, waiting for the
    // store to accept writes (see finishRun): the record then shows that outcome.
    bool outcomeRecorded = true;
};

// How submitRun satisfied a request: a new queued run, a finished ok run from the cache, or an
// identical run already queued or running.
enum class RunOrigin { created, cached, deduplicated };
struct RunSubmission {
    RunRecord run;
    RunOrigin origin = RunOrigin::created;
};

// ok needs resultJson; failed needs failureReason and may carry a partial result and curves.
struct RunOutcome {
    JobStatus status = JobStatus::ok;
    std::optional<std::string> resultJson;
    std::vector<Curve> curves;
    std::optional<std::string> failureReason;
    std::optional<double> wallSeconds;
};

enum class CancelOutcome { cancelled, requested, alreadyFinished, notFound };

struct RunFilter {
    std::optional<JobStatus> status;
    std::optional<std::string> kind;
    Paging paging;
};

struct SweepPoint {
    RunRequest run;
    std::string designParametersJson;
};

struct SweepRequest {
    std::string specJson;
    std::vector<SweepPoint> points;
};

struct StatusCounts {
    std::int64_t queued = 0, running = 0, ok = 0, failed = 0, cancelled = 0;
    std::int64_t total() const { return queued + running + ok + failed + cancelled; }
};

struct SweepRecord {
    std::int64_t id = 0;
    std::string specJson;
    JobStatus status = JobStatus::queued;
    std::int64_t createdAtMs = 0;
    std::optional<std::int64_t> finishedAtMs;
    StatusCounts runCounts;  // the status of each point's run
};

struct SweepRun {
    std::int64_t position = 0;
    std::int64_t runId = 0;
    std::string designParametersJson;
    JobStatus status = JobStatus::queued;
    double progress = 0;
};

struct SweepDetail {
    SweepRecord sweep;
    std::vector<SweepRun> runs;  // in point order
};

struct Correlation {
    std::string name;
    std::string form;  // e.g. "power_law"; the optimizer knows what it means
    std::string parametersJson;
    double rSquared = 0;
    std::string validRangeJson;
    std::int64_t sweepId = 0;
};

struct CorrelationRecord {
    std::int64_t id = 0;
    Correlation correlation;
    std::int64_t fittedAtMs = 0;
};

struct CalibrationRecord {
    std::int64_t id = 0;
    std::string targetsJson;
    JobStatus status = JobStatus::queued;
    std::optional<std::string> progressJson;
    std::optional<std::string> answerJson;
    std::optional<std::string> failureReason;
    std::int64_t createdAtMs = 0;
    std::optional<std::int64_t> startedAtMs;
    std::optional<std::int64_t> finishedAtMs;
};

// ok needs answerJson; failed needs failureReason.
struct CalibrationOutcome {
    JobStatus status = JobStatus::ok;
    std::optional<std::string> answerJson;
    std::optional<std::string> failureReason;
};

struct CalibrationFilter {
    std::optional<JobStatus> status;
    Paging paging;
};

// A soil report: its runs are submitted like a sweep's points, each with its role in the report
// (e.g. {"test": "shear", "seed": 1, "confining_kPa": 50}) as JSON text.
struct SoilReportRunRequest {
    RunRequest run;
    std::string roleJson;
};

struct SoilReportRecord {
    std::int64_t id = 0;
    std::string requestJson;
    JobStatus status = JobStatus::queued;
    std::optional<std::string> reportJson;
    std::optional<std::string> failureReason;
    std::int64_t createdAtMs = 0;
    std::optional<std::int64_t> finishedAtMs;
    StatusCounts runCounts;  // the status of each of its runs
};

struct SoilReportRun {
    std::int64_t position = 0;
    std::int64_t runId = 0;
    std::string roleJson;
    bool fromCache = false;  // a finished run answered it when the report was made
    JobStatus status = JobStatus::queued;
    double progress = 0;
};

struct SoilReportDetail {
    SoilReportRecord report;
    std::vector<SoilReportRun> runs;  // in the plan's order
};

// ok needs reportJson; failed needs failureReason; cancelled may carry either.
struct SoilReportOutcome {
    JobStatus status = JobStatus::ok;
    std::optional<std::string> reportJson;
    std::optional<std::string> failureReason;
};

// key: a hash of everything that made the packing, engine version included; the spec is kept
// so a key collision is refused at put instead of handing back a wrong packing.
struct Packing {
    std::string key;
    std::string engineVersion;
    std::string specJson;
    std::string data;  // opaque bytes (text or binary)
    std::int64_t particleCount = 0;
    double porosity = 0;
    double coordinationNumber = 0;
};

struct PackingRecord {
    Packing packing;
    std::int64_t createdAtMs = 0;
};

// One trial packing of the generation friction search (see packing_trials in schema.cpp).
struct PackingTrial {
    std::string relationKey;
    std::int64_t seed = 0;
    double targetPorosity = 0;
    double generationFrictionDeg = 0;
    double porosity = 0;
};

// finishRun's answer. recorded: the outcome is in the database. Otherwise the store could not
// write (`cause` says why, `condition` and `sqliteCode` what): the outcome is kept in memory and,
// when spilled, in the spill file beside the database, and is committed before the next write
// that goes through or at the next open.
struct RunRecording {
    bool recorded = true;
    bool spilled = false;
    StoreCondition condition = StoreCondition::ok;
    int sqliteCode = 0;
    std::string cause;
};

// Whether the store can write, from its last write (a success or SQLite's refusal), and the
// finished runs whose outcomes wait for it.
struct StoreHealth {
    StoreCondition condition = StoreCondition::ok;
    int sqliteCode = 0;  // of the refusal; 0 when ok
    std::string message;
    std::int64_t unrecordedRuns = 0;
    std::filesystem::path spillFile;
};

struct StoreDiagnostics {
    std::string journalMode;
    bool foreignKeys = false;
    std::int64_t busyTimeoutMs = 0;
    int schemaVersion = 0;
    int readerConnections = 0;
};

// For operators (`graincal store check|backup`): both open the file read-only and never write
// to it, so they are safe on a damaged file and beside a running server.
struct StoreCheck {
    bool intact = false;                // integrity_check and foreign_key_check are clean
    std::vector<std::string> problems;  // what they reported, or why the file cannot be read
    int schemaVersion = -1;             // -1 when it cannot be read
    int newestKnownVersion = 0;         // the newest this graincal can open
    std::int64_t keptOutcomes = 0;      // lines in the spill file beside it, not yet committed
};
StoreCheck checkStoreFile(const std::filesystem::path& path);
// Copies a consistent snapshot of `from` to `to` with SQLite's online backup (a server may keep
// writing meanwhile) and checks the copy; refuses to overwrite an existing `to`. Returns the
// pages copied.
std::int64_t backupStore(const std::filesystem::path& from, const std::filesystem::path& to);

class Store {
  public:
    // Creates the parent directories and the file if needed and applies pending migrations;
    // refuses a file whose schema is newer than this code knows.
    explicit Store(std::filesystem::path path = kDefaultDatabasePath, StoreOptions options = {});
    ~Store();
    Store(Store&&) noexcept;
    Store& operator=(Store&&) noexcept;

    // Runs: the job queue and the cache.
    RunSubmission submitRun(const RunRequest& request);
    std::optional<RunRecord> findCachedRun(const RunRequest& request);
    std::optional<RunRecord> claimNextRun();  // oldest queued -> running; no run claimed twice
    // Returns whether cancellation was requested, so the worker can stop.
    bool updateRunProgress(std::int64_t runId, double percent, std::string_view phase);
    // Throws StoreError for a malformed outcome or a run that is not running; when the database
    // refuses the write itself (full, read only, I/O error, busy past the retries) the outcome
    // is kept instead, and the run reads as finished with outcomeRecorded false.
    RunRecording finishRun(std::int64_t runId, const RunOutcome& outcome);
    // Commits the kept outcomes now (every write does it first anyway); returns how many wait.
    std::int64_t recordKeptOutcomes();
    CancelOutcome cancelRun(std::int64_t runId);
    // For startup: runs left running by a crash go back to the queue (those with a cancel
    // request become cancelled), each with its requeueReason. Outcomes kept in the spill file
    // by the last process are committed first, so their runs are not run again. Returns how
    // many were re-queued. Only call it while no worker
    // of any process is running.
    std::int64_t requeueInterruptedRuns();
    std::optional<RunRecord> getRun(std::int64_t runId);  // without its curves
    std::vector<Curve> getRunCurves(std::int64_t runId);  // in the order finished with
    Page<RunRecord> listRuns(const RunFilter& filter);    // newest first

    // Sweeps: each point is submitted like submitRun, all in one transaction. A sweep starts
    // queued; its status is the service's to set, the store only counts its runs' statuses.
    SweepDetail createSweep(const SweepRequest& request);
    void updateSweepStatus(std::int64_t sweepId, JobStatus status);
    std::optional<SweepDetail> getSweep(std::int64_t sweepId);
    Page<SweepRecord> listSweeps(const Paging& paging);  // newest first

    // Correlations: a put replaces the one with the same name and sweep; all or none are put.
    std::vector<CorrelationRecord> putCorrelations(const std::vector<Correlation>& correlations);
    std::optional<CorrelationRecord> getCorrelation(std::int64_t correlationId);
    std::vector<CorrelationRecord> listCorrelations(std::optional<std::int64_t> sweepId = {});

    // Calibrations: queued at creation, running from the first progress report.
    CalibrationRecord createCalibration(std::string_view targetsJson);
    void updateCalibrationProgress(std::int64_t calibrationId, std::string_view progressJson);
    void finishCalibration(std::int64_t calibrationId, const CalibrationOutcome& outcome);
    std::optional<CalibrationRecord> getCalibration(std::int64_t calibrationId);
    Page<CalibrationRecord> listCalibrations(const CalibrationFilter& filter);  // newest first
    /// The latest calibration finished ok whose request is exactly `targetsJson`, other than
    /// `except` (the one asking): the answer an identical request already has.
    std::optional<CalibrationRecord> findAnsweredCalibration(std::string_view targetsJson,
                                                             std::int64_t except = 0);

    // Soil reports: every run is submitted like submitRun and linked, all in one transaction.
    // Queued at creation, running when its study begins, finished once.
    SoilReportDetail createSoilReport(std::string_view requestJson,
                                      const std::vector<SoilReportRunRequest>& runs);
    void markSoilReportRunning(std::int64_t soilReportId);
    void finishSoilReport(std::int64_t soilReportId, const SoilReportOutcome& outcome);
    std::optional<SoilReportDetail> getSoilReport(std::int64_t soilReportId);
    Page<SoilReportRecord> listSoilReports(const Paging& paging);  // newest first

    // Packings: returns false when the key already holds this packing (the first one is kept).
    bool putPacking(const Packing& packing);
    std::optional<PackingRecord> getPacking(std::string_view key);
    // The generation friction search's trials: all or none are added; read newest first, at
    // most `limit`.
    void addPackingTrials(const std::vector<PackingTrial>& trials);
    std::vector<PackingTrial> packingTrials(std::string_view relationKey, std::int64_t limit = 200);

    // True when both PRAGMA integrity_check and PRAGMA foreign_key_check are clean.
    bool integrityCheck();
    StoreDiagnostics diagnostics();
    StoreHealth health();

  private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace graincal::db
