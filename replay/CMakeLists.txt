# The match log (writer and reader of .vsslog files, docs/log-format.md). SQLite appears only
# here; the core never sees it.
add_library(vsss_replay STATIC
  log_codec.cpp
  log_schema.cpp
  log_sqlite.cpp
  match_log_reader.cpp
  match_log_synthetic.cpp
  match_log_writer.cpp
  reexecution.cpp
  step_session.cpp)
target_link_libraries(vsss_replay
  PUBLIC vsss_core SQLite::SQLite3 Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json fmt::fmt)
