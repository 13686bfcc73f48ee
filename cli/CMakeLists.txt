# The `susano` executable: thin front ends over the libraries.
add_executable(susano
  main.cpp
  ball_command.cpp
  bench_command.cpp
  bench_plots.cpp
  match_command.cpp
  match_rendering.cpp
  render_command.cpp
  parse_util.cpp
  planned_commands.cpp
  scenario_command.cpp
)
target_include_directories(susano PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(susano PRIVATE susano_common susano_sim susano_scenarios susano_renderings CLI11::CLI11 nlohmann_json::nlohmann_json susano_warnings)
