# GoogleTest suites, one folder per module. Each suite is one executable; ctest sees every test case.

# susano_add_test(NAME name SOURCES a.cpp ... LIBS lib ...)
function(susano_add_test)
  cmake_parse_arguments(T "" "NAME" "SOURCES;LIBS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main susano_warnings)
  target_compile_definitions(${T_NAME} PRIVATE SUSANO_SOURCE_DIR="${SUSANO_SOURCE_DIR}")
  # Prefix each case with its suite executable so that `ctest -R common` selects a module.
  gtest_discover_tests(${T_NAME} TEST_PREFIX "${T_NAME}." DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT 600)
endfunction()

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(ai)
add_subdirectory(scenarios)
add_subdirectory(renderings)
add_subdirectory(cli)
