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
  possession.cpp
  roles/hungarian.cpp
  roles/role_assignment.cpp
  roles/time_cost.cpp
  team_frame.cpp
)
target_link_libraries(susano_ai
  PUBLIC susano_common
  PRIVATE susano_warnings)

if(SUSANO_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(ai_benchmark bench/evaluation_benchmark.cpp)
  target_link_libraries(ai_benchmark PRIVATE susano_ai benchmark::benchmark susano_warnings)
endif()
