find_package(GTest REQUIRED)
include(GoogleTest)

set(TEST_DEFINITIONS
  WALKER_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  WALKER_BINARY_DIR="${CMAKE_BINARY_DIR}"
  WALKER_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}"
  WALKER_CONTENT_DIR="${WALKER_CONTENT_DIR}"
  WALKER_SHARED_ASSETS="${PROJECT_SOURCE_DIR}/../shared/assets")

# Tests that need no GL context.
file(GLOB UNIT_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(unit_tests ${UNIT_TEST_SOURCES})
target_include_directories(unit_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(unit_tests PRIVATE ${TEST_DEFINITIONS})
target_link_libraries(unit_tests PRIVATE engine GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
if(TARGET pipeline)
  target_link_libraries(unit_tests PRIVATE pipeline)
endif()
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Tests that render through a headless GL context (EGL and OSMesa on Mesa's llvmpipe).
file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(gl_tests ${GL_TEST_SOURCES})
target_include_directories(gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gl_tests PRIVATE ${TEST_DEFINITIONS})
target_link_libraries(gl_tests PRIVATE engine GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
if(TARGET pipeline)
  target_link_libraries(gl_tests PRIVATE pipeline)
endif()
target_link_libraries(gl_tests PRIVATE walker_game)
add_dependencies(gl_tests walker content)
gtest_discover_tests(gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl)

# Command-line tests: each script in cli/ runs against the built executables.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli
    ENVIRONMENT "BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SRC=${PROJECT_SOURCE_DIR};WORK=${CMAKE_BINARY_DIR}/cli-work/${name};ASSETS=${PROJECT_SOURCE_DIR}/../shared/assets;CONTENT=${WALKER_CONTENT_DIR}"
    SKIP_RETURN_CODE 77)
endforeach()

if(WALKER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
