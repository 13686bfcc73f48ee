# Tests of sim/: physics against the closed-form ball model, robots, kicker, dribbler, inputs,
# determinism.
susano_add_test(NAME sim_physics_tests
  SOURCES
    ball_physics_test.cpp
    determinism_test.cpp
    input_validation_test.cpp
    kicker_dribbler_test.cpp
    robot_physics_test.cpp
  LIBS susano_sim)
