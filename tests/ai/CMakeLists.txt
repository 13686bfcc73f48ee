# Tests of ai/.
susano_add_test(NAME ai_tests SOURCES ai_config_test.cpp team_frame_test.cpp LIBS susano_ai)
# Possession, prediction, marking and interception (TDP eq. (1)-(13), the ball model).
susano_add_test(NAME ai_prediction_tests
  SOURCES
    allocation_counter.cpp
    ball_prediction_test.cpp
    bang_bang_test.cpp
    interception_test.cpp
    linear_prediction_test.cpp
    man_to_man_test.cpp
    possession_test.cpp
  LIBS susano_ai)

# Navigation: trajectories, obstacles, path search, motion control, and lock-step runs against
# the simulator (tests may link the simulator; ai/ itself never includes sim/).
susano_add_test(NAME ai_navigation_tests
  SOURCES
    allocation_counter.cpp
    navigation/approach_speed_limit_test.cpp
    navigation/detection_world.cpp
    navigation/motion_control_test.cpp
    navigation/navigation_lockstep_test.cpp
    navigation/navigator_test.cpp
    navigation/obstacles_test.cpp
    navigation/path_planner_test.cpp
    navigation/trajectory_test.cpp
  LIBS susano_ai susano_sim)
target_include_directories(ai_navigation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The tracker (ai/tracking): filters, ball choice, chips, delay (unit tests on synthetic frames),
# and measured against the simulator's ground truth under realistic vision (lock-step).
susano_add_test(NAME ai_tracker_tests
  SOURCES
    allocation_counter.cpp
    tracking/ball_flight_test.cpp
    tracking/robot_filter_test.cpp
    tracking/synthetic_vision.cpp
    tracking/tracker_harness.cpp
    tracking/tracker_measurement.cpp
    tracking/tracker_measurement_test.cpp
    tracking/tracker_test.cpp
  LIBS susano_ai susano_sim)
target_include_directories(ai_tracker_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Role assignment (Hungarian, tiers, hysteresis).
susano_add_test(NAME ai_roles_tests
  SOURCES
    allocation_counter.cpp
    roles/hungarian_test.cpp
    roles/role_assignment_test.cpp
  LIBS susano_ai)
target_include_directories(ai_roles_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Evaluation: shots, passes, the keeper's position, threats.
susano_add_test(NAME ai_evaluation_tests
  SOURCES
    allocation_counter.cpp
    evaluation/goalie_position_test.cpp
    evaluation/open_angles_test.cpp
    evaluation/pass_path_test.cpp
    evaluation/pass_sampler_test.cpp
    evaluation/pass_test.cpp
    evaluation/reach_test.cpp
    evaluation/shot_test.cpp
    evaluation/threat_test.cpp
  LIBS susano_ai)
target_include_directories(ai_evaluation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The plays (ai/plays): unit tests on hand-made worlds, and passes, shots, receptions and
# dribbling in lock-step with the simulator under the realistic preset.
susano_add_test(NAME ai_plays_tests
  SOURCES
    allocation_counter.cpp
    plays/play_harness.cpp
    plays/plays_lockstep_test.cpp
    plays/plays_test.cpp
  LIBS susano_ai susano_sim)
target_include_directories(ai_plays_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The strategies: lock-step situations and whole matches with the referee (linking the simulator
# and the scripted opponents).
susano_add_test(NAME ai_strategy_tests
  SOURCES
    allocation_counter.cpp
    strategies/ai_match.cpp
    strategies/ball_in_play_test.cpp
    strategies/situations_test.cpp
    strategies/super_strategy_test.cpp
    strategies/whole_match_test.cpp
    tactics/dribble_guard_test.cpp
    tactics/goalie_test.cpp
  LIBS susano_ai susano_sim susano_scenarios)
target_include_directories(ai_strategy_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
