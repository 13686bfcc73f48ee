# Tests of cli/.

# `susano render` run as a program: exit codes and messages.
susano_add_test(NAME cli_render_tests SOURCES render_command_test.cpp LIBS susano_common)
add_dependencies(cli_render_tests susano)
target_compile_definitions(cli_render_tests PRIVATE SUSANO_EXE="$<TARGET_FILE:susano>")
