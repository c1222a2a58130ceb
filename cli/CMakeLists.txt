add_executable(vsss bench_command.cpp main.cpp replay_command.cpp simulate_command.cpp tree_command.cpp)
target_link_libraries(vsss PRIVATE vsss_core vsss_sim vsss_replay CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
