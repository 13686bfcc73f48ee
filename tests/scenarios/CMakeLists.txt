# Tests of scenarios/: the controller registry and the scripted opponents, the play analysis,
# scenario files, expectations and the runner; and `susano scenario` as a program.
susano_add_test(NAME scenarios_tests
  SOURCES
    bench_statistics_test.cpp
    controller_registry_test.cpp
    observed_world_test.cpp
    play_analyzer_test.cpp
    scenario_file_test.cpp
    scenario_run_test.cpp
    scripted_controllers_test.cpp
    scripted_opponents_test.cpp
  LIBS susano_scenarios)

susano_add_test(NAME scenario_command_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/cli/susano_process.cpp
    scenario_command_test.cpp
  LIBS susano_common nlohmann_json::nlohmann_json)
target_compile_definitions(scenario_command_tests PRIVATE SUSANO_EXECUTABLE="$<TARGET_FILE:susano>")
add_dependencies(scenario_command_tests susano)

# Every scenario file shipped under scenarios/ is a ctest test of its own, run at three seeds.
# Expected-to-fail scenarios pass the test while they fail (the runner reports them apart).
file(GLOB_RECURSE SUSANO_SCENARIO_FILES CONFIGURE_DEPENDS
  RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/scenarios/*.scenario)
foreach(scenario ${SUSANO_SCENARIO_FILES})
  string(REGEX REPLACE "^scenarios/(.*)\\.scenario$" "\\1" scenario_name ${scenario})
  add_test(NAME scenario.${scenario_name}
    COMMAND $<TARGET_FILE:susano> scenario run ${scenario} --seeds 3
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(scenario.${scenario_name} PROPERTIES TIMEOUT 300 LABELS scenario)
endforeach()

# `susano bench` as a program: schema, determinism over --jobs and shards, bad input.
susano_add_test(NAME bench_command_tests
  SOURCES
    ${PROJECT_SOURCE_DIR}/tests/cli/susano_process.cpp
    bench_command_test.cpp
    json_schema_subset.cpp
  LIBS susano_common nlohmann_json::nlohmann_json)
target_compile_definitions(bench_command_tests PRIVATE SUSANO_EXECUTABLE="$<TARGET_FILE:susano>")
add_dependencies(bench_command_tests susano)
