# The graincal command, HTTP API and job queue (filled in by the service work).
