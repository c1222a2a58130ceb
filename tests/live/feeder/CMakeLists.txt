# A vision feeder for `vsss live` (loopback only), and the shell test that plays a short live
# match with it, then replays, verifies and queries the log as a user would.
add_executable(live_feeder live_feeder.cpp)
target_link_libraries(live_feeder PRIVATE vsss_live vsss_sim fmt::fmt)
add_test(NAME live.cli_record_and_verify
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/live_cli_test.sh $<TARGET_FILE:vsss>
                 $<TARGET_FILE:live_feeder>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
vsss_sanitize_tests(live.cli_record_and_verify)
