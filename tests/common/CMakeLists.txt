# Tests of common/.
susano_add_test(NAME common_tests
  SOURCES
    ball_model_test.cpp
    field_geometry_proto_test.cpp
    field_geometry_test.cpp
    geometry_test.cpp
  LIBS susano_common)
susano_add_test(NAME trace_tests SOURCES trace_test.cpp json_writer_test.cpp
  LIBS susano_common nlohmann_json::nlohmann_json)

# SSL wire protocols: exact bytes, and the descriptor pool against common/proto/PROTOCOLS.md.
susano_add_test(NAME proto_wire_test SOURCES proto_wire_test.cpp LIBS susano_proto)
susano_add_test(NAME proto_descriptor_test SOURCES proto_descriptor_test.cpp LIBS susano_proto)

# SSL log files: reader and writer.
susano_add_test(NAME ssl_log_test SOURCES ssl_log_test.cpp LIBS susano_ssl_log)
