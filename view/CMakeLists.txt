# vsss view (docs/viewer.md): the match in a browser. The HTTP server (Debian's cpp-httplib, built
# as a shared library whose header must see the same definitions: pkg-config gives them) stays
# in viewer_server.cpp; the API, the timeline and the page's assets are plain C++.
find_package(PkgConfig REQUIRED)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET GLOBAL cpp-httplib)

# The page's files as byte arrays (view/page_assets.h): a file edited makes CMake configure
# again, so that the binary serves what view/web/ holds.
file(GLOB vsss_page_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/web/*)
list(SORT vsss_page_files)
set(VSSS_PAGE_ARRAYS "")
set(VSSS_PAGE_ENTRIES "")
set(index 0)
foreach(file ${vsss_page_files})
  get_filename_component(name ${file} NAME)
  get_filename_component(ext ${file} LAST_EXT)
  if(ext STREQUAL ".html")
    set(type "text/html; charset=utf-8")
  elseif(ext STREQUAL ".js")
    set(type "text/javascript; charset=utf-8")
  elseif(ext STREQUAL ".css")
    set(type "text/css; charset=utf-8")
  else()
    message(FATAL_ERROR "view/web/${name}: no content type for '${ext}'")
  endif()
  file(READ ${file} hex HEX)
  string(LENGTH "${hex}" hex_length)
  math(EXPR size "${hex_length} / 2")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
  string(APPEND VSSS_PAGE_ARRAYS "constexpr char asset${index}[] = {${bytes}};\n")
  string(APPEND VSSS_PAGE_ENTRIES
         "      {\"${name}\", \"${type}\", std::string_view(asset${index}, ${size})},\n")
  math(EXPR index "${index} + 1")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${vsss_page_files})
configure_file(page_assets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp @ONLY)

add_library(vsss_view STATIC
  followed_log.cpp
  loaded_log.cpp
  match_timeline.cpp
  viewer_api.cpp
  viewer_server.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
target_link_libraries(vsss_view
  PUBLIC vsss_replay vsss_core Threads::Threads
  PRIVATE PkgConfig::HTTPLIB nlohmann_json::nlohmann_json fmt::fmt)
vsss_check_module_headers(vsss_view)
