# vsss export --mcap (docs/export.md): the MCAP writer, the Foxglove and vsss JSON messages, and the
# log -> channels mapping. Reads logs only through replay/. zstd, zlib (the CRC-32) and
# nlohmann_json stay inside its .cpp files.
find_package(PkgConfig REQUIRED)
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
find_package(ZLIB REQUIRED)

# The JSON schemas, embedded as text (export/json_schemas.h): the generated file is rebuilt when
# a schema changes.
file(GLOB vsss_schema_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/schemas/*.json)
list(SORT vsss_schema_files)
set(VSSS_SCHEMA_ENTRIES "")
foreach(file ${vsss_schema_files})
  get_filename_component(name ${file} NAME_WLE)
  file(READ ${file} text)
  string(APPEND VSSS_SCHEMA_ENTRIES "      {\"${name}\", R\"vsss_schema(${text})vsss_schema\"},\n")
endforeach()
# A schema edited makes CMake configure again, so that the embedded text follows it.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${vsss_schema_files})
configure_file(json_schemas.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/json_schemas.cpp @ONLY)

add_library(vsss_export STATIC
  json_text.cpp
  match_messages.cpp
  mcap_export.cpp
  mcap_writer.cpp
  scene_messages.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/json_schemas.cpp)
target_link_libraries(vsss_export
  PUBLIC vsss_replay vsss_core
  PRIVATE PkgConfig::ZSTD ZLIB::ZLIB nlohmann_json::nlohmann_json fmt::fmt)
vsss_check_module_headers(vsss_export)
