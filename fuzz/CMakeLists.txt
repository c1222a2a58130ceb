# The fuzz targets (docs/fuzzing.md): one per parser of outside input, each a
# LLVMFuzzerTestOneInput calling the project's own entry point. Two builds:
#  - the normal and sanitizer builds (GCC) link each with corpus_driver.cpp and run it once over
#    its committed seed corpus and regression inputs as a CTest test (fuzz.NAME): `make test`;
#  - VSSS_FUZZ (clang, build-fuzz/) links each with libFuzzer (-fsanitize=fuzzer; the libraries
#    are built with -fsanitize=fuzzer-no-link,address,undefined): `make fuzz` runs them long.
# They reuse the libraries as built; each adds one translation unit (two with the driver).
set(vsss_fuzz_dir ${CMAKE_CURRENT_SOURCE_DIR})

if(NOT VSSS_FUZZ)
  add_library(vsss_fuzz_corpus_driver OBJECT corpus_driver.cpp)
endif()

# vsss_add_fuzzer(NAME LIBS lib...): NAME.cpp; corpus in corpus/NAME, regressions in
# regressions/NAME, dictionary (optional) NAME.dict.
function(vsss_add_fuzzer name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${F_LIBS})
  # The shipped configuration, which some targets read beside their input (shipped_config.h).
  target_compile_definitions(${name} PRIVATE VSSS_FUZZ_CONFIG_DIR="${CMAKE_SOURCE_DIR}/config")
  if(VSSS_FUZZ)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(${name} PRIVATE vsss_fuzz_corpus_driver)
    string(REGEX REPLACE "_fuzzer$" "" short ${name})
    add_test(NAME fuzz.${short} COMMAND ${name} ${vsss_fuzz_dir}/corpus/${name}
                                        ${vsss_fuzz_dir}/regressions/${name})
    vsss_sanitize_tests(fuzz.${short})
  endif()
endfunction()

vsss_add_fuzzer(tree_xml_fuzzer LIBS vsss_core)
vsss_add_fuzzer(strategy_json_fuzzer LIBS vsss_core)
vsss_add_fuzzer(positioning_file_fuzzer LIBS vsss_positioning)
vsss_add_fuzzer(log_blob_fuzzer LIBS vsss_replay)
vsss_add_fuzzer(log_chunk_fuzzer LIBS vsss_replay)
vsss_add_fuzzer(firasim_packet_fuzzer LIBS vsss_live)
vsss_add_fuzzer(referee_packet_fuzzer LIBS vsss_live)
vsss_add_fuzzer(viewer_http_fuzzer LIBS vsss_view PkgConfig::HTTPLIB nlohmann_json::nlohmann_json)
# The match log the viewer serves while the requests are fuzzed: 6 frames, both teams traced
# (docs/fuzzing.md says how it was made), so that an answer costs little.
target_compile_definitions(viewer_http_fuzzer PRIVATE
  VSSS_FUZZ_VIEWER_LOG="${CMAKE_SOURCE_DIR}/tests/data/logs/format_2_0_6_frames.vsslog")
