# Tests of cli/: they run the built `susano` executable and check its output and exit codes.
susano_add_test(NAME cli_tests
  SOURCES
    susano_process.cpp
    ball_command_test.cpp
    match_command_test.cpp
    usage_test.cpp
  LIBS susano_common nlohmann_json::nlohmann_json GTest::gmock)
target_compile_definitions(cli_tests PRIVATE SUSANO_EXECUTABLE="$<TARGET_FILE:susano>")
# The tests run the executable, so building them builds it first.
add_dependencies(cli_tests susano)
