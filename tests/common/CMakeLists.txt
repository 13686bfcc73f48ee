# Tests of common/.
susano_add_test(NAME trace_tests SOURCES trace_test.cpp LIBS susano_common)
