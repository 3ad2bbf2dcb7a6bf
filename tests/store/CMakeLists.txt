# The store's tests: real SQLite files in a temporary directory, no mocks.
find_package(SQLite3 REQUIRED)

add_executable(store_tests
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
target_include_directories(store_tests PRIVATE ${PROJECT_SOURCE_DIR}/store/src)
target_link_libraries(store_tests PRIVATE graincal_store SQLite::SQLite3 GTest::gtest_main)
gtest_discover_tests(store_tests TEST_PREFIX "store.")
