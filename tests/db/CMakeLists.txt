# The store's tests: real SQLite files in a temporary directory, no mocks.
find_package(SQLite3 REQUIRED)

add_executable(db_tests
  migration_runner_test.cpp
  run_cache_test.cpp
  run_listing_test.cpp
  run_queue_test.cpp
  records_test.cpp
  store_opening_test.cpp
  sweep_test.cpp
  verbatim_text_test.cpp
)
# The migration runner is internal; its test reaches it through the library's private headers.
target_include_directories(db_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../db/src)
target_link_libraries(db_tests PRIVATE graincal_db SQLite::SQLite3 GTest::gtest_main)
gtest_discover_tests(db_tests TEST_PREFIX "db.")
