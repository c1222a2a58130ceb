target_sources(vsss_core PRIVATE referee_command.cpp)
