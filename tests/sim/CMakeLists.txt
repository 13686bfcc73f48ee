# Tests of sim/: physics against the closed-form ball model, robots, kicker, dribbler, inputs,
# determinism.
susano_add_test(NAME sim_physics_tests
  SOURCES
    ball_physics_test.cpp
    determinism_test.cpp
    input_validation_test.cpp
    dribbler_test.cpp
    kicker_test.cpp
    robot_physics_test.cpp
  LIBS susano_sim)

# Tests of the simulated vision: cameras, realism, random numbers, the delay queue, frames.
susano_add_test(NAME sim_vision_tests
  SOURCES
    camera_test.cpp
    packet_delay_queue_test.cpp
    random_test.cpp
    vision_realism_test.cpp
    vision_test.cpp
  LIBS susano_sim)

# Tests of the referee (referee/): game controller flow, automatic referee fouls, placement positions.
susano_add_test(NAME sim_referee_tests
  SOURCES
    referee/ball_placement_test.cpp
    referee/referee_flow_test.cpp
    referee/referee_fouls_test.cpp
  LIBS susano_sim)
# The referee tests in referee/ share this folder's simulator helpers (sim_test_util.h).
target_include_directories(sim_referee_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# Tests of the match loop: determinism, observations, trace and SSL log recordings.
susano_add_test(NAME sim_match_tests SOURCES match_test.cpp LIBS susano_sim susano_scenarios)
