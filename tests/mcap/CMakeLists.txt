# vsss export --mcap read back by @mcap/core (npm, pinned in package.json + package-lock.json and
# installed by scripts/install-deps.sh with npm ci; nothing is downloaded here). Skipped, with the
# reason, only when node or the installed packages are missing: make test installs both.
find_program(VSSS_NODE node)
if(VSSS_NODE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/@mcap/core/package.json)
  add_test(NAME mcap.export_read_by_mcap_core
           COMMAND ${CMAKE_COMMAND} -E env VSSS=$<TARGET_FILE:vsss>
                   ${VSSS_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/mcap_export.test.mjs
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
else()
  # CTest's skip: the test prints why and exits with the code SKIP_RETURN_CODE names.
  set(reason "node or tests/mcap/node_modules missing: run scripts/install-deps.sh")
  add_test(NAME mcap.export_read_by_mcap_core
           COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${reason}")
  set_tests_properties(mcap.export_read_by_mcap_core PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
vsss_sanitize_tests(mcap.export_read_by_mcap_core)
