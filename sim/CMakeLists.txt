# susano_sim: the simulated world on Box2D (physics), the referee (game controller and automatic
# referee), and later vision and the match loop.
add_library(susano_sim
  autoref.cpp
  ball.cpp
  ball_placement.cpp
  contact_router.cpp
  field_bodies.cpp
  game_controller.cpp
  game_events.cpp
  game_state.cpp
  motion_control.cpp
  referee_config.cpp
  robot.cpp
  robot_body.cpp
  sim_config.cpp
  simulator.cpp
  wheel_kinematics.cpp
)
target_link_libraries(susano_sim
  PUBLIC susano_common box2d::box2d
  PRIVATE susano_warnings)
