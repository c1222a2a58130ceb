target_sources(vsss_core PRIVATE composites.cpp decorators.cpp executing_leaf.cpp params.cpp tree.cpp tree_loader.cpp
                                 tree_printer.cpp vocabulary.cpp)
target_link_libraries(vsss_core PUBLIC pugixml::pugixml fmt::fmt)
