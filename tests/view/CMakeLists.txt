vsss_add_test(test_view SOURCES viewer_api_test.cpp followed_log_test.cpp
              LIBS vsss_view vsss_sim_recording PkgConfig::HTTPLIB nlohmann_json::nlohmann_json
                   SQLite::SQLite3)
