# sanitizers.no_findings (cmake/sanitizers.cmake): fails when a program of the sanitizer build
# reported anything while the tests ran, listing each report's program and summary; the full
# report is in the output of the test that ran it.
if(EXISTS ${FINDINGS})
  file(READ ${FINDINGS} findings)
  if(NOT findings STREQUAL "")
    message(FATAL_ERROR "sanitizer reports while the tests ran (search the test output for "
                        "each summary):\n${findings}")
  endif()
endif()
message(STATUS "no sanitizer report")
