vsss_add_test(test_core_bt SOURCES scripted_leaf.cpp composites_test.cpp decorators_test.cpp
              tree_loader_test.cpp tree_trace_test.cpp executing_leaf_test.cpp LIBS vsss_bt)
