target_sources(vsss_core PRIVATE team.cpp team_config.cpp)
