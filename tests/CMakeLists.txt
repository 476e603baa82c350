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
target_link_libraries(unit_tests PRIVATE engine inspect GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
if(TARGET pipeline)
  target_link_libraries(unit_tests PRIVATE pipeline)
endif()
gtest_discover_tests(unit_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)

# Tests that render through a headless GL context (EGL and OSMesa on Mesa's llvmpipe).
file(GLOB GL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gl/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_executable(gl_tests ${GL_TEST_SOURCES})
target_include_directories(gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(gl_tests PRIVATE ${TEST_DEFINITIONS})
target_link_libraries(gl_tests PRIVATE engine inspect GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB)
if(TARGET pipeline)
  target_link_libraries(gl_tests PRIVATE pipeline)
endif()
target_link_libraries(gl_tests PRIVATE walker_game)
add_dependencies(gl_tests walker content)
gtest_discover_tests(gl_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS gl
                     ENVIRONMENT WALKER_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache)

# Command-line tests: each script in cli/ runs against the built executables.
file(GLOB CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.sh)
foreach(script ${CLI_TESTS})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME cli.${name} COMMAND bash ${script})
  set_tests_properties(cli.${name} PROPERTIES LABELS cli
    ENVIRONMENT "WALKER_CACHE_DIR=${CMAKE_BINARY_DIR}/model-cache;BIN=${CMAKE_RUNTIME_OUTPUT_DIRECTORY};SRC=${PROJECT_SOURCE_DIR};WORK=${CMAKE_BINARY_DIR}/cli-work/${name};ASSETS=${PROJECT_SOURCE_DIR}/../shared/assets;CONTENT=${WALKER_CONTENT_DIR}"
    SKIP_RETURN_CODE 77)
endforeach()

# The module layering: every #include in engine/, tools/ and game/ follows the CMake links, and the
# links follow the module order. The injected includes show that the check catches an edge against
# the order (content above animation) and one to a module that is not linked (animation to
# graphics): these two pass when the check reports exactly that edge.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(LAYERS_CHECK ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/cli/include_layers.py
    --layers ${CMAKE_BINARY_DIR}/module_layers.json --root ${PROJECT_SOURCE_DIR})
add_test(NAME layering.includes COMMAND ${LAYERS_CHECK})
add_test(NAME layering.rejects_content_including_animation
         COMMAND ${LAYERS_CHECK} --inject engine/content/model_data.h:engine/animation/pose.h)
add_test(NAME layering.rejects_animation_including_graphics
         COMMAND ${LAYERS_CHECK} --inject engine/animation/pose.cpp:engine/graphics/gl.h)
set_tests_properties(layering.rejects_content_including_animation PROPERTIES
  PASS_REGULAR_EXPRESSION "model_data.h:[0-9]+: includes engine/animation/pose.h \\(walker_animation\\), but walker_content does not link")
set_tests_properties(layering.rejects_animation_including_graphics PROPERTIES
  PASS_REGULAR_EXPRESSION "pose.cpp:[0-9]+: includes engine/graphics/gl.h \\(walker_graphics\\), but walker_animation does not link")
set_tests_properties(layering.includes layering.rejects_content_including_animation
                     layering.rejects_animation_including_graphics PROPERTIES LABELS cli)

# The installed tree: an outside project finds walker, links walker::animation and poses the
# installed hero; the installed tools run without the build tree. The outside project uses this
# build's compiler, and its sanitizer flags, since it links these static libraries.
set(CONSUMER_FLAGS "")
if(WALKER_SANITIZE)
  set(CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install.outside_project
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/check_install.sh ${CMAKE_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/install-test ${CMAKE_CXX_COMPILER}
                 "${CONSUMER_FLAGS}")
set_tests_properties(install.outside_project PROPERTIES LABELS cli)

if(WALKER_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
