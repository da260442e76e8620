# cmake -DMSG=... -P fail.cmake: an e2e test whose prerequisite is missing fails with this message.
message(FATAL_ERROR "e2e: cannot run: ${MSG}")
