# susano_scenarios: scripted opponents (and, with later issues, scenario files, the runner,
# expectations and the benchmark).
add_library(susano_scenarios
  observed_world.cpp
  scripted/scripted_team.cpp
  scripted/chaser_controller.cpp
  scripted/controller_registry.cpp
  scripted/idle_controller.cpp
  scripted/motion.cpp
)
target_link_libraries(susano_scenarios
  PUBLIC susano_common
  PRIVATE susano_warnings)
