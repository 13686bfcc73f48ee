# Tests of cli/: they run the built `susano` executable and check its output and exit codes.

# Usage, `susano ball` and `susano match` run as a program.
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

# `susano render` run as a program: exit codes and messages.
susano_add_test(NAME cli_render_tests SOURCES render_command_test.cpp LIBS susano_common)
add_dependencies(cli_render_tests susano)
target_compile_definitions(cli_render_tests PRIVATE SUSANO_EXE="$<TARGET_FILE:susano>")
