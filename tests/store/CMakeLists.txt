# The store's tests: real SQLite files in a temporary directory, no mocks.
find_package(SQLite3 REQUIRED)

# The VFS that makes a disk full or failing on demand; the service's tests use it too.
add_library(faulty_disk STATIC faulty_disk.cpp)
target_include_directories(faulty_disk PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(faulty_disk PUBLIC SQLite::SQLite3)

# The second process of the lock tests.
add_executable(hold_write_lock hold_write_lock.cpp)
target_link_libraries(hold_write_lock PRIVATE SQLite::SQLite3)

add_executable(store_tests
  migration_runner_test.cpp
  run_cache_test.cpp
  run_listing_test.cpp
  run_queue_test.cpp
  soil_report_test.cpp
  records_test.cpp
  store_faults_test.cpp
  store_opening_test.cpp
  sweep_test.cpp
  verbatim_text_test.cpp
)
# The migration runner is internal; its test reaches it through the library's private headers.
target_include_directories(store_tests PRIVATE ${PROJECT_SOURCE_DIR}/store/src)
target_link_libraries(store_tests PRIVATE graincal_store faulty_disk SQLite::SQLite3
                                          GTest::gtest_main)
target_compile_definitions(store_tests
  PRIVATE GRAINCAL_HOLD_WRITE_LOCK="$<TARGET_FILE:hold_write_lock>")
add_dependencies(store_tests hold_write_lock)
gtest_discover_tests(store_tests TEST_PREFIX "store.")
