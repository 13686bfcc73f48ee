# susano_sim: the simulated world on Box2D (physics), and later vision, referee and the match loop.
add_library(susano_sim
  ball.cpp
  contact_router.cpp
  field_bodies.cpp
  motion_control.cpp
  robot.cpp
  robot_body.cpp
  sim_config.cpp
  simulator.cpp
  wheel_kinematics.cpp
)
target_link_libraries(susano_sim
  PUBLIC susano_common box2d::box2d
  PRIVATE susano_warnings)

if(SUSANO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(sim_benchmark bench/step_benchmark.cpp)
  target_link_libraries(sim_benchmark PRIVATE susano_sim benchmark::benchmark susano_warnings)
endif()
