# The service, by job: jobs/ (the run queue, worker pool, studies and cluster ranks), export/ (the
# calibrated material for graincal, Yade and LIGGGHTS) and http/ (the API, the page's files, serve).
add_subdirectory(jobs)
add_subdirectory(export)
add_subdirectory(http)
