# Tests of common/.
susano_add_test(NAME common_tests
  SOURCES
    geometry_test.cpp
  LIBS susano_common)
