# The behaviour-tree engine: nodes, tree files (pugixml, PRIVATE), the tick recorder.
add_library(vsss_bt STATIC composites.cpp decorators.cpp executing_leaf.cpp params.cpp tree.cpp
                           tree_loader.cpp tree_printer.cpp vocabulary.cpp)
target_link_libraries(vsss_bt PUBLIC vsss_clock vsss_core_base PRIVATE pugixml::pugixml fmt::fmt)
vsss_check_module_headers(vsss_bt)
