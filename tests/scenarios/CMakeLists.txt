# Tests of scenarios/: the controller registry and the scripted opponents, the play analysis,
# scenario files, expectations and the runner.
susano_add_test(NAME scenarios_tests
  SOURCES
    scripted_opponents_test.cpp
  LIBS susano_scenarios)
