# susano_proto: C++ generated from the SSL wire protocols (see PROTOCOLS.md in this folder, the
# design doc the .proto files were written from). Flat folder: files import each other by bare name.
# Generated code lands in the build tree and is compiled without the project's warning flags.
set(SUSANO_PROTO_FILES
  # SSL-Vision (current version)
  messages_robocup_ssl_detection.proto
  messages_robocup_ssl_geometry.proto
  messages_robocup_ssl_wrapper.proto
  # Tracked vision (ssl-game-controller variant)
  messages_robocup_ssl_detection_tracked.proto
  messages_robocup_ssl_wrapper_tracked.proto
  # Game controller
  ssl_gc_common.proto
  ssl_gc_geometry.proto
  ssl_gc_game_event.proto
  ssl_gc_referee_message.proto
  # Simulation protocol (package sslsim)
  ssl_simulation_robot_control.proto
  ssl_simulation_robot_feedback.proto
  ssl_simulation_config.proto
  ssl_simulation_control.proto
  ssl_simulation_error.proto
  ssl_simulation_synchronous.proto
  ssl_simulation_custom_erforce_robot_spec.proto
  ssl_simulation_custom_erforce_realism.proto
  # grSim legacy protocol
  grSim_Packet.proto
  grSim_Commands.proto
  grSim_Replacement.proto
  grSim_Robotstatus.proto
  # Susano's own files: scenarios (documented in scenarios/README.md), the AI's parameters
  # (docs/ai.md)
  scenario.proto
  ai_config.proto
)

add_library(susano_proto ${SUSANO_PROTO_FILES})
target_link_libraries(susano_proto PUBLIC protobuf::libprotobuf)
# The generated code uses its own [[deprecated]] enum values (e.g. Referee's INDIRECT_FREE_YELLOW):
# no deprecation warnings when compiling it, and SYSTEM so that files including it get none.
target_include_directories(susano_proto SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
target_compile_options(susano_proto PRIVATE -Wno-deprecated-declarations)
protobuf_generate(
  TARGET susano_proto
  LANGUAGE cpp
  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
