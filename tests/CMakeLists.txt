if(SVOGI_FUZZ)
  add_subdirectory(fuzz)
  return()
endif()

find_package(GTest REQUIRED)
include(GoogleTest)

set(SVOGI_TEST_OUTPUT ${CMAKE_BINARY_DIR}/test-output)
set(SVOGI_TEST_ENV
  "MESA_SHADER_CACHE_DIR=${CMAKE_BINARY_DIR}/mesa-shader-cache"
  "SVOGI_TEST_OUTPUT=${SVOGI_TEST_OUTPUT}")

# CPU-side tests: scene import and its error paths, CPU references, image tools. Built with ASan/UBSan in CI.
file(GLOB SVOGI_CPU_TEST_SOURCES CONFIGURE_DEPENDS cpu/*.cpp)
add_executable(svogi_cpu_tests ${SVOGI_CPU_TEST_SOURCES} support/GltfWriter.cpp)
target_include_directories(svogi_cpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(svogi_cpu_tests PRIVATE svogi_core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
svogi_target_defaults(svogi_cpu_tests)
target_compile_definitions(svogi_cpu_tests PRIVATE SVOGI_TEST_OUTPUT_DIR="${SVOGI_TEST_OUTPUT}")
gtest_discover_tests(svogi_cpu_tests PROPERTIES ENVIRONMENT "${SVOGI_TEST_ENV}" DISCOVERY_TIMEOUT 60)

if(NOT SVOGI_SANITIZE)
  # GPU tests on whatever GL 4.5 the machine has (llvmpipe here), headless through EGL.
  file(GLOB SVOGI_GPU_TEST_SOURCES CONFIGURE_DEPENDS gpu/*.cpp)
  add_executable(svogi_gpu_tests ${SVOGI_GPU_TEST_SOURCES} support/GltfWriter.cpp support/GpuTest.cpp
                                  support/RoomSuite.cpp)
  target_include_directories(svogi_gpu_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(svogi_gpu_tests PRIVATE SVOGI_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/goldens"
                                                     SVOGI_TEST_OUTPUT_DIR="${SVOGI_TEST_OUTPUT}")
  target_link_libraries(svogi_gpu_tests PRIVATE svogi_engine GTest::gtest nlohmann_json::nlohmann_json CLI11::CLI11)
  svogi_target_defaults(svogi_gpu_tests)
  gtest_discover_tests(svogi_gpu_tests PROPERTIES ENVIRONMENT "${SVOGI_TEST_ENV}" DISCOVERY_TIMEOUT 120)

  # The generated room suite's rooms and cached references (scripts/suite-references.sh).
  add_executable(svogi_suite suite/SuiteTool.cpp support/GltfWriter.cpp support/RoomSuite.cpp)
  target_include_directories(svogi_suite PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(svogi_suite PRIVATE svogi_engine nlohmann_json::nlohmann_json)
  svogi_target_defaults(svogi_suite)

  # The suite through the command line (scripts/suite-sweep.sh), for measuring any settings on it.
  add_test(NAME suite_sweep COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/suite_sweep_test.sh ${CMAKE_SOURCE_DIR}
           ${CMAKE_BINARY_DIR})
  set_tests_properties(suite_sweep PROPERTIES ENVIRONMENT "${SVOGI_TEST_ENV}")

  # The command line: help, errors (one line, non-zero exit), headless output files.
  add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:svogi> ${CMAKE_SOURCE_DIR}
           ${SVOGI_TEST_OUTPUT}/cli)
  set_tests_properties(cli PROPERTIES ENVIRONMENT "${SVOGI_TEST_ENV}")

  # A real window under Xvfb (GLFW needs an X server).
  find_program(XVFB_RUN xvfb-run)
  if(XVFB_RUN)
    add_test(NAME window_xvfb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/window_test.sh $<TARGET_FILE:svogi>
             ${CMAKE_SOURCE_DIR} ${SVOGI_TEST_OUTPUT}/window)
    set_tests_properties(window_xvfb PROPERTIES ENVIRONMENT "${SVOGI_TEST_ENV}")
  endif()
endif()

# The house style: clang-format (.clang-format) changes no C++ file.
add_test(NAME format COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/format_test.sh ${CMAKE_SOURCE_DIR})

# Which folder of engine/ may include which (cmake/Layers.cmake): passes never include each other.
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/CheckLayers.cmake)
