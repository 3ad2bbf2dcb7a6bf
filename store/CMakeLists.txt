# The SQLite store: schema, migrations, typed queries and the run cache. Knows no other stage:
# what it stores arrives as JSON text.
find_package(SQLite3 REQUIRED)

add_library(graincal_store STATIC
  src/calibrations.cpp
  src/connection_pool.cpp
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
  src/stored_correlations.cpp
  src/sweeps.cpp
)
target_include_directories(graincal_store PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(graincal_store
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json
  PUBLIC Threads::Threads)
