# The build shows the layers (docs/architecture.md, "Dependencies"): every module links its
# implementation details PRIVATE, and its headers, which any dependent may include, must not
# include them. vsss_check_module_headers(TARGET) compiles the headers of the calling folder with
# only what TARGET gives its users, and with the headers of TARGET's PRIVATE dependencies
# replaced by ones that stop the compiler with a message naming the leak; and sees that each
# header compiles on its own (below, in vsss_check_headers). A
# dependency whose headers are off the default search path (OMPL, Eigen, OpenCV, Graphviz, the
# generated protobuf code) cannot be reached from such a header at all, so it needs no poison.
# tests/build/header_check_test.sh checks that a leak really fails the build.

# Header names of each library a module may link PRIVATE, as the project's sources include them.
set(VSSS_POISON_pugixml__pugixml "pugixml.hpp")
set(VSSS_POISON_nlohmann_json__nlohmann_json "nlohmann/json.hpp;nlohmann/json_fwd.hpp")
set(VSSS_POISON_fmt__fmt "fmt/core.h;fmt/format.h;fmt/ranges.h;fmt/ostream.h")
set(VSSS_POISON_CGAL__CGAL "CGAL/config.h")
set(VSSS_POISON_SQLite__SQLite3 "sqlite3.h")
set(VSSS_POISON_box2d__box2d "box2d/box2d.h")
set(VSSS_POISON_CLI11__CLI11 "CLI/CLI.hpp")
set(VSSS_POISON_PkgConfig__ZSTD "zstd.h")
set(VSSS_POISON_PkgConfig__XXHASH "xxhash.h")
set(VSSS_POISON_PkgConfig__CAIRO "cairo.h;cairo-pdf.h")
set(VSSS_POISON_ZLIB__ZLIB "zlib.h")
set(VSSS_POISON_protobuf__libprotobuf "google/protobuf/message.h;google/protobuf/stubs/common.h")

# The libraries TARGET hands on to its users, transitively.
function(_vsss_public_closure target out)
  set(seen "")
  set(todo ${target})
  while(todo)
    list(POP_FRONT todo t)
    if(NOT TARGET ${t} OR t IN_LIST seen)
      continue()
    endif()
    list(APPEND seen ${t})
    get_target_property(iface ${t} INTERFACE_LINK_LIBRARIES)
    if(iface)
      foreach(dep ${iface})
        if(NOT dep MATCHES "^\\$<")  # $<LINK_ONLY:x>: linked, not handed on
          list(APPEND todo ${dep})
        endif()
      endforeach()
    endif()
  endwhile()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

function(vsss_check_headers target)
  # The sanitizer build compiles no header on its own: these objects never run, and the normal
  # build checks the same headers; nor does the fuzz build.
  if(VSSS_SANITIZE OR VSSS_FUZZ)
    return()
  endif()
  _vsss_public_closure(${target} public)
  get_target_property(type ${target} TYPE)
  set(private "")
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    get_target_property(linked ${target} LINK_LIBRARIES)
    foreach(dep ${linked})
      if(dep AND NOT dep IN_LIST public)
        list(APPEND private ${dep})
      endif()
    endforeach()
  endif()
  set(poison_dir ${CMAKE_CURRENT_BINARY_DIR}/${target}_header_check/poison)
  foreach(dep ${private})
    string(REPLACE "::" "__" key "${dep}")
    foreach(header ${VSSS_POISON_${key}})
      file(CONFIGURE OUTPUT ${poison_dir}/${header} CONTENT
           "#error \"${dep} is a PRIVATE dependency of ${target}: a header of its module must not include ${header}\"\n")
    endforeach()
  endforeach()
  # Two properties, checked at the cost of as few compilations as possible (each costs about 1.4 s,
  # nearly all of it parsing the headers a header includes):
  # - no header includes a PRIVATE dependency: all the folder's headers in one unit, with the
  #   poison above;
  # - every header compiles on its own, with only what TARGET gives its users: a header whose .cpp
  #   includes it first (as style.md asks) is checked by that .cpp; every other one gets a unit
  #   of its own.
  set(sources "")
  set(together "")
  foreach(header ${ARGN})
    file(RELATIVE_PATH rel ${CMAKE_SOURCE_DIR} ${header})
    string(APPEND together "#include \"${rel}\"\n")
    string(REGEX REPLACE "\\.h$" ".cpp" own_cpp ${header})
    set(first_include "")
    if(EXISTS ${own_cpp})
      file(STRINGS ${own_cpp} first_include REGEX "^#include " LIMIT_COUNT 1)
    endif()
    if(first_include STREQUAL "#include \"${rel}\"")
      continue()
    endif()
    string(MAKE_C_IDENTIFIER ${rel} id)
    set(src ${CMAKE_CURRENT_BINARY_DIR}/${target}_header_check/${id}.cpp)
    file(CONFIGURE OUTPUT ${src} CONTENT "#include \"${rel}\"  // compiles on its own\n")
    list(APPEND sources ${src})
  endforeach()
  if(together)
    set(src ${CMAKE_CURRENT_BINARY_DIR}/${target}_header_check/all_headers_of_${target}.cpp)
    file(CONFIGURE OUTPUT ${src} CONTENT "// Every header of ${target}, with only what it gives its users.\n${together}")
    list(APPEND sources ${src})
  endif()
  if(sources)
    add_library(${target}_header_check OBJECT ${sources})
    # Each unit must stay one header alone: never batched with others.
    set_target_properties(${target}_header_check PROPERTIES UNITY_BUILD OFF)
    target_include_directories(${target}_header_check BEFORE PRIVATE ${poison_dir})
    target_link_libraries(${target}_header_check PRIVATE ${target})
  endif()
endfunction()

# Every header in the calling folder.
function(vsss_check_module_headers target)
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
  vsss_check_headers(${target} ${headers})
endfunction()
