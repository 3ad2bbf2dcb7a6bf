# graincal bench: the benchmarks, apart from the product's libraries (public headers only). They
# print figures and assert nothing; the suite never runs them.
find_package(CLI11 REQUIRED)

graincal_stage_library(graincal_bench
  SOURCES
  src/bench_command.cpp
  src/quasi_static_bench.cpp
  src/recovery_bench.cpp
  src/scatter_bench.cpp
  src/scheduling_bench.cpp
  PUBLIC graincal_jobs graincal_lab graincal_calibration graincal_store CLI11::CLI11
)
