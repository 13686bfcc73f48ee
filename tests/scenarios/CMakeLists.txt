# Tests of scenarios/: what scripted controllers see (ObservedWorld), the scripted controllers and
# their motion helpers.
susano_add_test(NAME scenarios_tests
  SOURCES
    observed_world_test.cpp
    scripted_controllers_test.cpp
  LIBS susano_scenarios)
