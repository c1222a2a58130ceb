# The layering check itself is checked: a module whose header includes a PRIVATE dependency must
# fail to build (cmake/header_check.cmake), and the same module without the leak must build.
add_test(NAME build.header_check_catches_private_leak
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/header_check_test.sh ${CMAKE_COMMAND}
                 ${CMAKE_SOURCE_DIR}/cmake/header_check.cmake)
vsss_sanitize_tests(build.header_check_catches_private_leak)
