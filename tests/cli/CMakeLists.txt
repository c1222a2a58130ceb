# The `vsss` command end to end.
add_test(NAME cli.tree_validate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tree_validate_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.simulate COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/simulate_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.physics_compare COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/physics_compare_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.replay COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/replay_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.format_1_0_log COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/format_1_0_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.tree_leaves COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tree_leaves_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/outputs_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
add_test(NAME cli.option_values COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/option_values_test.sh $<TARGET_FILE:vsss>
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
