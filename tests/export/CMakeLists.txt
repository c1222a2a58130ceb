# The MCAP writer's record layout, read back with zstd and zlib.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)
vsss_add_test(test_export SOURCES mcap_writer_test.cpp scene_messages_test.cpp
              LIBS vsss_export PkgConfig::ZSTD ZLIB::ZLIB nlohmann_json::nlohmann_json)
