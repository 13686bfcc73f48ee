# susano_proto: C++ generated from the SSL wire protocols (see ../../../shared/design/PROTOCOLS.md).
# Generated code lands in the build tree and is compiled without the project's warning flags.
set(SUSANO_PROTO_FILES
  # filled in by the protocol work (issue 2)
)

add_library(susano_proto ${SUSANO_PROTO_FILES})
target_link_libraries(susano_proto PUBLIC protobuf::libprotobuf)
target_include_directories(susano_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(
  TARGET susano_proto
  LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
