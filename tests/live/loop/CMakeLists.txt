# `vsss live` end to end, over loopback UDP and a pseudo-terminal: the tests run the real binary
# (VSSS_BINARY) as a child process. Suites are named live_<what> for `ctest -R live`.
foreach(what loopback serial)
  set(name test_live_${what})
  vsss_add_test(${name} SOURCES live_${what}_test.cpp
    LIBS vsss_live vsss_replay vsss_sim nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE VSSS_BINARY="$<TARGET_FILE:vsss>")
  add_dependencies(${name} vsss)
endforeach()
