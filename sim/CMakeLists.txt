# susano_sim: the simulated world on Box2D (physics), the referee (game controller and automatic
# referee), the simulated vision and the match loop.
add_library(susano_sim
  ball.cpp
  camera.cpp
  contact_router.cpp
  dribbler.cpp
  field_bodies.cpp
  kicker.cpp
  log_recorder.cpp
  match.cpp
  motion_control.cpp
  packet_delay_queue.cpp
  random.cpp
  referee/autoref.cpp
  referee/ball_placement.cpp
  referee/continuation.cpp
  referee/engine_detectors.cpp
  referee/game_event_rules.cpp
  referee/game_events.cpp
  referee/game_state.cpp
  referee/referee_config.cpp
  referee/referee_engine.cpp
  referee/referee_message.cpp
  referee/stage_rules.cpp
  referee/state_machine.cpp
  robot.cpp
  robot_body.cpp
  sim_config.cpp
  simulator.cpp
  trace_recorder.cpp
  vision.cpp
  vision_geometry.cpp
  vision_realism.cpp
  wheel_kinematics.cpp
)
target_link_libraries(susano_sim
  PUBLIC susano_common box2d::box2d
  PRIVATE susano_warnings)

# Box2D's profiling timer replaced by a no-op (box2d_timer.cpp): its objects go into every program
# that links susano_sim, where they take the place of the library's definitions.
add_library(susano_box2d_timer OBJECT box2d_timer.cpp)
target_link_libraries(susano_box2d_timer PRIVATE box2d::box2d)
target_sources(susano_sim INTERFACE $<TARGET_OBJECTS:susano_box2d_timer>)

if(SUSANO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sim_benchmark bench/step_benchmark.cpp bench/vision_benchmark.cpp)
  target_link_libraries(sim_benchmark PRIVATE susano_sim benchmark::benchmark susano_warnings)
endif()
