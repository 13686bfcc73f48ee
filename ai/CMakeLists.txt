# susano_ai: the Susano team AI (MCT Susano Logics 2019 design). Sees only observations (common),
# never the simulator.
add_library(susano_ai
  ball_prediction.cpp
  bang_bang.cpp
  evaluation/goalie_position.cpp
  evaluation/open_angles.cpp
  evaluation/pass.cpp
  evaluation/pass_path.cpp
  evaluation/pass_risk.cpp
  evaluation/pass_sampler.cpp
  evaluation/passing_lane.cpp
  evaluation/reach.cpp
  evaluation/shot.cpp
  evaluation/threat.cpp
  interception.cpp
  man_to_man.cpp
  navigation/motion_constraints.cpp
  navigation/motion_control.cpp
  navigation/navigation_geometry.cpp
  navigation/navigator.cpp
  navigation/obstacles.cpp
  navigation/path_planner.cpp
  navigation/robot_model.cpp
  navigation/trajectory_1d.cpp
  navigation/trajectory_2d.cpp
  possession.cpp
  roles/hungarian.cpp
  roles/role_assignment.cpp
  roles/time_cost.cpp
  strategies/formation.cpp
  strategies/formation_strategy.cpp
  strategies/free_kick_ours_strategy.cpp
  strategies/game_memory.cpp
  strategies/halt_strategy.cpp
  strategies/kickoff_ours_strategy.cpp
  strategies/penalty_ours_strategy.cpp
  strategies/penalty_theirs_strategy.cpp
  strategies/placement_ours_strategy.cpp
  strategies/role_table.cpp
  strategies/running_strategy.cpp
  strategies/set_piece_kicker.cpp
  strategies/super_strategy.cpp
  strategies/timeout_strategy.cpp
  susano_ai.cpp
  tactics/ball_tactics.cpp
  tactics/goalie.cpp
  tactics/kick_choice.cpp
  tactics/robot_skills.cpp
  team_frame.cpp
  tracking/acceleration_estimator.cpp
  tracking/ball_filter.cpp
  tracking/ball_track.cpp
  tracking/ball_tracker.cpp
  tracking/camera_model.cpp
  tracking/capture_clock.cpp
  tracking/chip_fit.cpp
  tracking/command_history.cpp
  tracking/onboard_model.cpp
  tracking/robot_filter.cpp
  tracking/robot_tracker.cpp
  tracking/tracker.cpp
)
target_link_libraries(susano_ai
  PUBLIC susano_common
  PRIVATE susano_warnings)

if(SUSANO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ai_benchmark
    bench/evaluation_benchmark.cpp
    bench/navigation_benchmark.cpp
    bench/tracker_benchmark.cpp)
  target_link_libraries(ai_benchmark PRIVATE susano_ai benchmark::benchmark susano_warnings)
endif()
