# Tests of common/.
susano_add_test(NAME common_tests
  SOURCES
    ball_model_test.cpp
    field_geometry_test.cpp
    geometry_test.cpp
    trace_test.cpp
  LIBS susano_common)
