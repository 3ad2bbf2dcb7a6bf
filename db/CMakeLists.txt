# The SQLite store: schema, migrations, typed queries and the run cache.
find_package(SQLite3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)

add_library(graincal_db STATIC
  src/calibrations.cpp
  src/connection_pool.cpp
  src/correlations.cpp
  src/curve_encoding.cpp
  src/job_status.cpp
  src/migrations.cpp
  src/packings.cpp
  src/run_queries.cpp
  src/run_queue.cpp
  src/run_rows.cpp
  src/schema.cpp
  src/spec_hash.cpp
  src/sqlite.cpp
  src/store.cpp
  src/sweeps.cpp
)
target_include_directories(graincal_db PUBLIC include)
target_link_libraries(graincal_db
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json
  PUBLIC Threads::Threads)
