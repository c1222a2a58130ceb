# The `vsss` command end to end: each NAME_test.sh runs as cli.NAME with the vsss binary as its
# argument, from the source root (it reads config/ and tests/data/).
foreach(name tree_validate simulate physics_compare replay tree_leaves outputs option_values
             config_keys bad_logs batch slurm export view upgrade figure)
  add_test(NAME cli.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/${name}_test.sh $<TARGET_FILE:vsss>
           WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
  vsss_sanitize_tests(cli.${name})
endforeach()
# The format 1.0 fixture's test keeps the name the CI history knows it by.
add_test(NAME cli.format_1_0_log COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_1_0_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
vsss_sanitize_tests(cli.format_1_0_log)
# The last release of format 1 (1.2), which format 2's reader must still read as it did.
add_test(NAME cli.format_1_2_log COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_1_2_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
vsss_sanitize_tests(cli.format_1_2_log)
