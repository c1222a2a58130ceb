# The match log (writer and reader of .vsslog files, docs/log-format.md) and re-execution.
# SQLite appears only in this module's .cpp files; its users never see it.
add_library(vsss_replay STATIC
  frame_inspection.cpp
  inspection_json.cpp
  inspection_text.cpp
  bit_stream.cpp
  log_chunk.cpp
  log_codec.cpp
  log_schema.cpp
  log_sqlite.cpp
  log_summary.cpp
  log_upgrade.cpp
  match_log_reader.cpp
  match_log_synthetic.cpp
  match_log_writer.cpp
  recorded_sides.cpp
  reexecution.cpp
  step_session.cpp
  summary_recorder.cpp)
# zstd compresses the chunks of format 2, xxHash checksums them (replay/log_chunk.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(XXHASH REQUIRED IMPORTED_TARGET libxxhash)
target_link_libraries(vsss_replay
  PUBLIC vsss_core Threads::Threads
  PRIVATE SQLite::SQLite3 nlohmann_json::nlohmann_json fmt::fmt vsss_version
          PkgConfig::ZSTD PkgConfig::XXHASH
          # How the log is put on disk without destroying what is at its path.
          vsss_platform)
vsss_check_module_headers(vsss_replay)
