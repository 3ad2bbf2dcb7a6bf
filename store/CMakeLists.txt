# The SQLite store: schema, migrations, typed queries and the run cache. Knows no other stage:
# what it stores arrives as JSON text.
find_package(SQLite3 REQUIRED)

graincal_stage_library(graincal_store
  SOURCES
  src/calibrations.cpp
  src/connection_pool.cpp
  src/curve_encoding.cpp
  src/job_status.cpp
  src/maintenance.cpp
  src/kept_outcomes.cpp
  src/migrations.cpp
  src/packings.cpp
  src/run_queries.cpp
  src/run_queue.cpp
  src/run_rows.cpp
  src/schema.cpp
  src/spec_hash.cpp
  src/sqlite.cpp
  src/store.cpp
  src/stored_correlations.cpp
  src/soil_reports.cpp
  src/sweeps.cpp
  PUBLIC Threads::Threads
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json
)
