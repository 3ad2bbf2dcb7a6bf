# Jobs: the laboratories runs go to (the DEM one, the service's), the worker pool and run broker,
# sweeps and calibrations as studies, and the same over MPI ranks.
graincal_stage_library(graincal_jobs
  SOURCES
  src/calibration_candidates_json.cpp
  src/cluster.cpp
  src/dem_measurements.cpp
  src/run_backend.cpp
  src/log.cpp
  src/run_broker.cpp
  src/run_execution.cpp
  src/store_refusal.cpp
  src/studies.cpp
  src/study_queue.cpp
  src/worker_pool.cpp
  PUBLIC graincal_calibration graincal_lab graincal_store nlohmann_json::nlohmann_json Threads::Threads
)
if(GRAINCAL_MPI)
  target_sources(graincal_jobs PRIVATE src/mpi_session.cpp src/rank_coordinator.cpp
                                       src/rank_worker.cpp)
  target_compile_definitions(graincal_jobs PRIVATE GRAINCAL_MPI=1)
  target_link_libraries(graincal_jobs PRIVATE MPI::MPI_CXX)
endif()
