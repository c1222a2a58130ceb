# The sanitizer build's own check (cmake/sanitizers.cmake): its finding log catches each kind of
# report. Only that build has sanitizers to check.
if(VSSS_SANITIZE)
  add_executable(finding_log_canary finding_log_canary.cpp)
  add_test(NAME sanitizers.finding_log_catches_every_kind
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/finding_log_test.sh
                   $<TARGET_FILE:finding_log_canary>)
  vsss_sanitize_tests(sanitizers.finding_log_catches_every_kind)
endif()
