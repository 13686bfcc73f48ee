# susano_scenarios: the controller registry and the scripted opponents, the play analysis
# (passes, interceptions, shots, goals), scenario files, expectations and the runner.
add_library(susano_scenarios
  analysis/match_play_input.cpp
  analysis/play_analyzer.cpp
  controller_registry.cpp
  expectations/expectation.cpp
  expectations/expectation_checker.cpp
  expectations/predicate.cpp
  file/scenario_file.cpp
  runner/batch_run.cpp
  runner/junit_report.cpp
  runner/scenario_run.cpp
  scripts/robot_script.cpp
  observed_world.cpp
  scripted/chaser_controller.cpp
  scripted/controller_registry.cpp
  scripted/idle_controller.cpp
  scripted/lanes.cpp
  scripted/marker_controller.cpp
  scripted/motion.cpp
  scripted/passer_controller.cpp
  scripted/runner_controller.cpp
  scripted/scripted_controllers.cpp
  scripted/scripted_team.cpp
  scripted/shooter_controller.cpp
  scripted/skills.cpp
  scripted/wall_controller.cpp
)
find_package(Threads REQUIRED)
target_link_libraries(susano_scenarios
  PUBLIC susano_common susano_sim susano_ai
  PRIVATE susano_warnings Threads::Threads)
