// The store's schema as ordered migrations (see migrations.hpp).
//
// Choices that hold across tables:
// - Timestamps are INTEGER unix milliseconds (UTC): they sort, compare and subtract directly.
// - Tables are STRICT so a value of the wrong type is refused instead of silently stored.
// - JSON columns hold the caller's text verbatim and are CHECKed with json_valid(); the store
//   never rewrites them. Status columns are CHECKed against the life cycle in JobStatus.
// - Nothing has ON DELETE CASCADE: the store never deletes, and a foreign key violation is an
//   error, not a clean-up.
//
// Curves are one row per curve holding a BLOB of little-endian IEEE-754 doubles, row-major
// (point_count rows x the columns named in columns_json). Curves are written once, when a run
// finishes, and always read whole for fitting or plotting, never queried point by point. A row
// per point would mean ~10^4 rows per run, inserts an order of magnitude slower, and an index
// several times the data's size; the blob is exact (no decimal round trip), compact, and loads
// in one read. The CHECK on its length ties it to point_count and the column count.

#include "migrations.hpp"

namespace graincal::db {
namespace {

constexpr const char* kInitialSchema = R"sql(
CREATE TABLE packings (
    key                 TEXT    PRIMARY KEY CHECK (length(key) > 0),
    engine_version      TEXT    NOT NULL CHECK (length(engine_version) > 0),
    spec_json           TEXT    NOT NULL CHECK (json_valid(spec_json)),
    data                BLOB    NOT NULL,
    particle_count      INTEGER NOT NULL CHECK (particle_count >= 0),
    porosity            REAL    NOT NULL CHECK (porosity >= 0 AND porosity < 1),
    coordination_number REAL    NOT NULL CHECK (coordination_number >= 0),
    created_at          INTEGER NOT NULL
) STRICT;

-- A run is one virtual laboratory test. spec_hash narrows the cache lookup; the cache decides
-- equality on spec_json itself, so a hash collision can only cost a miss, never a wrong answer.
CREATE TABLE runs (
    id               INTEGER PRIMARY KEY,
    spec_json        TEXT    NOT NULL CHECK (json_valid(spec_json)),
    spec_hash        TEXT    NOT NULL,
    engine_version   TEXT    NOT NULL CHECK (length(engine_version) > 0),
    kind             TEXT    NOT NULL CHECK (length(kind) > 0),
    status           TEXT    NOT NULL
                     CHECK (status IN ('queued', 'running', 'ok', 'failed', 'cancelled')),
    progress         REAL    NOT NULL DEFAULT 0 CHECK (progress BETWEEN 0 AND 100),
    phase            TEXT    NOT NULL DEFAULT '',
    cancel_requested INTEGER NOT NULL DEFAULT 0 CHECK (cancel_requested IN (0, 1)),
    attempts         INTEGER NOT NULL DEFAULT 0 CHECK (attempts >= 0),
    created_at       INTEGER NOT NULL,
    started_at       INTEGER,
    finished_at      INTEGER,
    wall_seconds     REAL    CHECK (wall_seconds >= 0),
    result_json      TEXT    CHECK (result_json IS NULL OR json_valid(result_json)),
    failure_reason   TEXT
) STRICT;
CREATE INDEX runs_by_spec ON runs (spec_hash, engine_version);
CREATE INDEX runs_by_status ON runs (status, id);

CREATE TABLE run_curves (
    run_id       INTEGER NOT NULL REFERENCES runs (id),
    position     INTEGER NOT NULL CHECK (position >= 0),
    name         TEXT    NOT NULL,
    columns_json TEXT    NOT NULL
                 CHECK (json_valid(columns_json) AND json_type(columns_json) = 'array'),
    point_count  INTEGER NOT NULL CHECK (point_count >= 0),
    samples      BLOB    NOT NULL
                 CHECK (length(samples) = 8 * point_count * json_array_length(columns_json)),
    PRIMARY KEY (run_id, position),
    UNIQUE (run_id, name)
) STRICT;

-- A sweep's points keep their order; two points with the same canonical spec share one run,
-- and so may points of different sweeps.
CREATE TABLE sweeps (
    id          INTEGER PRIMARY KEY,
    spec_json   TEXT    NOT NULL CHECK (json_valid(spec_json)),
    status      TEXT    NOT NULL
                CHECK (status IN ('queued', 'running', 'ok', 'failed', 'cancelled')),
    created_at  INTEGER NOT NULL,
    finished_at INTEGER
) STRICT;

CREATE TABLE sweep_runs (
    sweep_id               INTEGER NOT NULL REFERENCES sweeps (id),
    position               INTEGER NOT NULL CHECK (position >= 0),
    run_id                 INTEGER NOT NULL REFERENCES runs (id),
    design_parameters_json TEXT    NOT NULL CHECK (json_valid(design_parameters_json)),
    PRIMARY KEY (sweep_id, position)
) WITHOUT ROWID, STRICT;
CREATE INDEX sweep_runs_by_run ON sweep_runs (run_id);

CREATE TABLE correlations (
    id               INTEGER PRIMARY KEY,
    sweep_id         INTEGER NOT NULL REFERENCES sweeps (id),
    name             TEXT    NOT NULL CHECK (length(name) > 0),
    form             TEXT    NOT NULL CHECK (length(form) > 0),
    parameters_json  TEXT    NOT NULL CHECK (json_valid(parameters_json)),
    r_squared        REAL    NOT NULL,
    valid_range_json TEXT    NOT NULL CHECK (json_valid(valid_range_json)),
    fitted_at        INTEGER NOT NULL,
    UNIQUE (sweep_id, name)
) STRICT;

CREATE TABLE calibrations (
    id             INTEGER PRIMARY KEY,
    targets_json   TEXT    NOT NULL CHECK (json_valid(targets_json)),
    status         TEXT    NOT NULL
                   CHECK (status IN ('queued', 'running', 'ok', 'failed', 'cancelled')),
    progress_json  TEXT    CHECK (progress_json IS NULL OR json_valid(progress_json)),
    answer_json    TEXT    CHECK (answer_json IS NULL OR json_valid(answer_json)),
    failure_reason TEXT,
    created_at     INTEGER NOT NULL,
    started_at     INTEGER,
    finished_at    INTEGER
) STRICT;
CREATE INDEX calibrations_by_status ON calibrations (status, id);
)sql";

// A run records the interpretation's version beside the engine's; the cache matches both. The
// runs stored before have none: '0', which no interpretation has, so they stay in the store,
// listed as stale, and are never served from the cache.
constexpr const char* kInterpretationVersion = R"sql(
ALTER TABLE runs ADD COLUMN interpretation_version TEXT NOT NULL DEFAULT '0'
    CHECK (length(interpretation_version) > 0);
DROP INDEX runs_by_spec;
CREATE INDEX runs_by_spec ON runs (spec_hash, engine_version, interpretation_version);
)sql";

// What the generation friction search learns: the porosity each trial packing reached at its
// friction, per grading and sample (relation_key: the hash of what makes a packing but its seed,
// target and tolerance, engine version included), so that the next search starts near its answer.
constexpr const char* kPackingTrials = R"sql(
CREATE TABLE packing_trials (
    id                      INTEGER PRIMARY KEY,
    relation_key            TEXT    NOT NULL CHECK (length(relation_key) > 0),
    seed                    INTEGER NOT NULL,
    target_porosity         REAL    NOT NULL CHECK (target_porosity > 0 AND target_porosity < 1),
    generation_friction_deg REAL    NOT NULL
                            CHECK (generation_friction_deg >= 0 AND generation_friction_deg < 90),
    porosity                REAL    NOT NULL CHECK (porosity >= 0 AND porosity < 1),
    created_at              INTEGER NOT NULL
) STRICT;
CREATE INDEX packing_trials_by_relation ON packing_trials (relation_key, id);
)sql";

// A run put back in the queue because the process running it stopped says so, with when and on
// which attempt: otherwise a user sees a run that was running start over with no word on why.
constexpr const char* kRequeueReason = R"sql(
ALTER TABLE runs ADD COLUMN requeue_reason TEXT;
)sql";

// A soil report (issue 23) is a campaign of runs like a sweep's: its runs are linked in order,
// each with what it is in the report (test, seed, stress) and whether the cache answered it when
// the report was made; its progress is counted from the runs' statuses, never stored twice.
constexpr const char* kSoilReports = R"sql(
CREATE TABLE soil_reports (
    id             INTEGER PRIMARY KEY,
    request_json   TEXT    NOT NULL CHECK (json_valid(request_json)),
    status         TEXT    NOT NULL
                   CHECK (status IN ('queued', 'running', 'ok', 'failed', 'cancelled')),
    report_json    TEXT    CHECK (report_json IS NULL OR json_valid(report_json)),
    failure_reason TEXT,
    created_at     INTEGER NOT NULL,
    finished_at    INTEGER
) STRICT;

CREATE TABLE soil_report_runs (
    soil_report_id INTEGER NOT NULL REFERENCES soil_reports (id),
    position       INTEGER NOT NULL CHECK (position >= 0),
    run_id         INTEGER NOT NULL REFERENCES runs (id),
    role_json      TEXT    NOT NULL CHECK (json_valid(role_json)),
    from_cache     INTEGER NOT NULL CHECK (from_cache IN (0, 1)),
    PRIMARY KEY (soil_report_id, position)
) WITHOUT ROWID, STRICT;
CREATE INDEX soil_report_runs_by_run ON soil_report_runs (run_id);
)sql";

constexpr Migration kMigrations[] = {
    {1, "initial schema: packings, runs, curves, sweeps, correlations, calibrations",
     kInitialSchema},
    {2, "runs record the interpretation version", kInterpretationVersion},
    {3, "packing_trials: what the generation friction search learns", kPackingTrials},
    {4, "runs say why they were re-queued", kRequeueReason},
    {5, "soil_reports: Hardening Soil campaigns and their runs", kSoilReports},
};

}  // namespace

std::span<const Migration> schemaMigrations() {
    return kMigrations;
}

}  // namespace graincal::db
