# The HTTP service (filled in by the service work).
add_library(graincal_server INTERFACE)
