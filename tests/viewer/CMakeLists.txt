# vsss view's page in headless Chromium (Debian's chromium) driven by puppeteer-core (npm, pinned
# in package.json + package-lock.json and installed by scripts/install-deps.sh with npm ci;
# nothing is downloaded here). Screenshots go to the build folder's tests/viewer/screenshots.
# Skipped, with the reason, only when node, chromium or the installed packages are missing: make
# test installs them.
# What the page test and tests/viewer/measure.mjs record a log again with, at the pace of live
# play.
add_executable(viewer_paced_record paced_record.cpp)
target_link_libraries(viewer_paced_record PRIVATE vsss_replay)

find_program(VSSS_NODE node)
find_program(VSSS_CHROMIUM chromium)
if(VSSS_NODE AND VSSS_CHROMIUM AND
   EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/puppeteer-core/package.json)
  add_test(NAME viewer.page_in_chromium
           COMMAND ${CMAKE_COMMAND} -E env VSSS=$<TARGET_FILE:vsss>
                   PACED_RECORD=$<TARGET_FILE:viewer_paced_record> CHROMIUM=${VSSS_CHROMIUM}
                   SCREENSHOTS=${CMAKE_CURRENT_BINARY_DIR}/screenshots
                   ${VSSS_NODE} --test ${CMAKE_CURRENT_SOURCE_DIR}/viewer_page.test.mjs
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  set_tests_properties(viewer.page_in_chromium PROPERTIES TIMEOUT 300)
else()
  set(reason "node, chromium or tests/viewer/node_modules missing: run scripts/install-deps.sh")
  add_test(NAME viewer.page_in_chromium COMMAND ${CMAKE_COMMAND} -E echo "SKIPPED: ${reason}")
  set_tests_properties(viewer.page_in_chromium PROPERTIES SKIP_REGULAR_EXPRESSION "SKIPPED:")
endif()
vsss_sanitize_tests(viewer.page_in_chromium)

