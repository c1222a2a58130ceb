# Live play: FIRASim and VSSReferee over UDP, the radio over a serial port, the real-time loop.
# Protobuf reaches only protocol_codec.cpp (and the generated code, built as its own library
# with its own include path), so the rest of the build never sees its headers.
find_package(Protobuf REQUIRED)

add_library(vsss_live_proto STATIC
  proto/common.proto
  proto/command.proto
  proto/replacement.proto
  proto/packet.proto
  proto/vssref_common.proto
  proto/vssref_command.proto
  proto/vssref_placement.proto)
# APPEND_PATH: protoc sees the files from proto/ itself, so each is registered under the name
# the others import it by ("common.proto"); the generated files land side by side.
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/proto)
protobuf_generate(TARGET vsss_live_proto LANGUAGE cpp APPEND_PATH
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/proto)
target_include_directories(vsss_live_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/proto)
# protoc gives every generated file the same file-local names: one file per unit.
set_target_properties(vsss_live_proto PROPERTIES UNITY_BUILD OFF)
target_link_libraries(vsss_live_proto PUBLIC protobuf::libprotobuf)
# Generated code is not ours to fix.
target_compile_options(vsss_live_proto PRIVATE -w)

add_library(vsss_live STATIC
  endpoint.cpp
  firasim_output.cpp
  frame_timeline.cpp
  live_loop.cpp
  live_metadata.cpp
  packet_sanity.cpp
  protocol_codec.cpp
  radio_packet.cpp
  realtime_priority.cpp
  referee_score.cpp
  serial_port.cpp
  serial_radio_output.cpp
  signal_watch.cpp
  status_line.cpp
  udp_socket.cpp)
target_link_libraries(vsss_live
  PUBLIC vsss_core vsss_replay
  PRIVATE vsss_live_proto fmt::fmt vsss_version)
vsss_check_module_headers(vsss_live)
# Heavy third-party headers: a unit of their own (cmake/unity_build.cmake).
vsss_own_unit(protocol_codec.cpp)
