# The sanitizer build's test harness (VSSS_SANITIZE, docs/testing.md). Every test runs with the
# sanitizers' options and the committed suppressions (tests/sanitizers/) in its ENVIRONMENT, which
# the programs it starts inherit; every program logs each sanitizer report's summary to one file
# (tests/sanitizers/finding_log.cpp), cleared before the tests and checked after them all, so a
# report is a failure even when a test discards the stderr of a program it expects to fail.
set(VSSS_SANITIZER_FINDINGS ${CMAKE_BINARY_DIR}/sanitizer-findings.txt)
set(vsss_sanitizer_dir ${CMAKE_SOURCE_DIR}/tests/sanitizers)
# The options are ':'-separated: a source path holding ':' would break them.
if(CMAKE_SOURCE_DIR MATCHES ":" OR CMAKE_BINARY_DIR MATCHES ":")
  message(FATAL_ERROR "VSSS_SANITIZE: the source and build paths must not contain ':'")
endif()
# detect_stack_use_after_return: also catches a pointer to a returned function's locals;
# check_initialization_order/strict_init_order: a global initialised from another file's global.
# print_summary for UBSan too, so its reports reach the finding log.
set(VSSS_SANITIZER_ENVIRONMENT
    "ASAN_OPTIONS=detect_leaks=1:detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1"
    "UBSAN_OPTIONS=print_stacktrace=1:print_summary=1:halt_on_error=1"
    "LSAN_OPTIONS=suppressions=${vsss_sanitizer_dir}/lsan.supp:print_suppressions=0"
    "VSSS_SANITIZER_FINDINGS=${VSSS_SANITIZER_FINDINGS}")

# vsss_sanitize_tests(NAME...): the environment and the finding-log fixture for tests added with
# add_test in the calling folder.
function(vsss_sanitize_tests)
  if(VSSS_SANITIZE)
    set_tests_properties(${ARGN} PROPERTIES ENVIRONMENT "${VSSS_SANITIZER_ENVIRONMENT}"
                                            FIXTURES_REQUIRED sanitizer_findings)
  endif()
endfunction()

# vsss_sanitize_discovered_tests(TARGET): the same for the tests gtest_discover_tests finds in
# TARGET when CTest runs (its list, TARGET_TESTS, exists only then): a file CTest includes after
# the discovered tests' own.
function(vsss_sanitize_discovered_tests target)
  if(VSSS_SANITIZE)
    set(script ${CMAKE_CURRENT_BINARY_DIR}/${target}_sanitizer.cmake)
    file(CONFIGURE OUTPUT ${script} CONTENT "if(${target}_TESTS)
  set_tests_properties(\${${target}_TESTS} PROPERTIES
                       ENVIRONMENT [==[${VSSS_SANITIZER_ENVIRONMENT}]==]
                       FIXTURES_REQUIRED sanitizer_findings)
endif()
" @ONLY)
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
  endif()
endfunction()

# The finding log, emptied before the first test and checked after the last (calling folder).
function(vsss_add_sanitizer_finding_check)
  add_test(NAME sanitizers.findings_cleared
           COMMAND ${CMAKE_COMMAND} -E rm -f ${VSSS_SANITIZER_FINDINGS})
  set_tests_properties(sanitizers.findings_cleared PROPERTIES FIXTURES_SETUP sanitizer_findings)
  add_test(NAME sanitizers.no_findings
           COMMAND ${CMAKE_COMMAND} -DFINDINGS=${VSSS_SANITIZER_FINDINGS}
                   -P ${CMAKE_SOURCE_DIR}/cmake/check_sanitizer_findings.cmake)
  set_tests_properties(sanitizers.no_findings PROPERTIES FIXTURES_CLEANUP sanitizer_findings)
endfunction()

# Every program of the build (in DIR and below) gets the finding log's hook.
function(vsss_sanitize_programs dir)
  add_library(vsss_sanitizer_finding_log OBJECT ${vsss_sanitizer_dir}/finding_log.cpp)
  _vsss_link_finding_log(${dir})
endfunction()
function(_vsss_link_finding_log dir)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t ${targets})
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "EXECUTABLE")
      target_link_libraries(${t} PRIVATE vsss_sanitizer_finding_log)
    endif()
  endforeach()
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub ${subdirs})
    _vsss_link_finding_log(${sub})
  endforeach()
endfunction()
