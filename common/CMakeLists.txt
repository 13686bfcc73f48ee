# susano_common: value types, geometry, field, ball model, robot specs, SSL log files, and the
# controller interface. Depends on the generated protocol library only.
add_subdirectory(proto)

configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/common/version.h @ONLY)

# SSL log files (recordings of vision and referee packets): a library of its own so that it builds
# and tests with the generated protocol library alone.
add_library(susano_ssl_log ssl_log.cpp)
target_include_directories(susano_ssl_log PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(susano_ssl_log
  PUBLIC susano_proto
  PRIVATE susano_warnings)

add_library(susano_common
  ball_model.cpp
  field_geometry.cpp
  field_geometry_proto.cpp
  geometry.cpp
  json_writer.cpp
  line_file.cpp
  number_checks.cpp
  referee_situation.cpp
  text_format_errors.cpp
  trace.cpp
)
target_include_directories(susano_common PUBLIC
  ${PROJECT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(susano_common
  PUBLIC susano_proto Eigen3::Eigen
  PRIVATE susano_warnings nlohmann_json::nlohmann_json ZLIB::ZLIB)
target_link_libraries(susano_common PUBLIC susano_ssl_log)
