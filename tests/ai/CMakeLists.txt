# Tests of ai/.
susano_add_test(NAME ai_tests SOURCES team_frame_test.cpp LIBS susano_ai)
