target_sources(vsss_core PRIVATE assistant_behaviours.cpp behaviours.cpp conditions.cpp
                                 goalkeeper_behaviours.cpp main_behaviours.cpp robot_context.cpp)
