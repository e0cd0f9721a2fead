cmake_minimum_required(VERSION 3.25)
project(svogi LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

option(SVOGI_SANITIZE "Build the CPU-side tests with ASan and UBSan" OFF)
option(SVOGI_BUILD_TESTS "Build the tests" ON)
option(SVOGI_FUZZ "Build the scene loader's libFuzzer target (clang) instead of everything else" OFF)
if(SVOGI_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SVOGI_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  set(SVOGI_SANITIZE ON)  # the fuzzer runs under ASan + UBSan, over the GL-free core only
endif()

# ---- third-party (Debian packages only; their headers are SYSTEM so our -Werror does not apply) ----
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_package(glm REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

find_library(IMGUI_LIBRARY NAMES imgui REQUIRED)
find_path(IMGUI_INCLUDE_DIR imgui.h PATH_SUFFIXES imgui REQUIRED)
find_path(STB_INCLUDE_DIR stb_image.h PATH_SUFFIXES stb REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)

add_library(svogi_imgui INTERFACE)
target_include_directories(svogi_imgui SYSTEM INTERFACE ${IMGUI_INCLUDE_DIR} ${IMGUI_INCLUDE_DIR}/backends)
target_compile_definitions(svogi_imgui INTERFACE GLFW_INCLUDE_NONE)
target_link_libraries(svogi_imgui INTERFACE ${IMGUI_LIBRARY} PkgConfig::STB PkgConfig::GLFW ${CMAKE_DL_LIBS})

# tinygltf's implementation, compiled once without our warning flags (stb's comes from libstb).
add_library(svogi_thirdparty STATIC engine/thirdparty/TinyGltf.cpp)
target_include_directories(svogi_thirdparty SYSTEM PUBLIC ${STB_INCLUDE_DIR} ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(svogi_thirdparty PUBLIC nlohmann_json::nlohmann_json PkgConfig::STB)
set_target_properties(svogi_thirdparty PROPERTIES POSITION_INDEPENDENT_CODE ON)

# ---- our code ----
set(SVOGI_WARNINGS -Wall -Wextra -Werror)
set(SVOGI_SAN_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
if(SVOGI_FUZZ)
  # Coverage for the fuzzer in our code and in tinygltf, whose parsing it exercises most.
  set(SVOGI_SAN_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=all)
  target_compile_options(svogi_thirdparty PRIVATE ${SVOGI_SAN_FLAGS})
endif()

function(svogi_target_defaults target)
  target_compile_options(${target} PRIVATE ${SVOGI_WARNINGS})
  if(SVOGI_SANITIZE)
    target_compile_options(${target} PRIVATE ${SVOGI_SAN_FLAGS})
    target_link_options(${target} PRIVATE ${SVOGI_SAN_FLAGS})
  endif()
endfunction()

# One static library per folder of engine/, linked to the folders below it. The layers (which folder may
# include which) are cmake/Layers.cmake; the `layers` test checks every #include against them.
include(cmake/Layers.cmake)
function(svogi_folder folder)
  file(GLOB sources CONFIGURE_DEPENDS engine/${folder}/*.cpp)
  if(NOT sources)  # headers only
    add_library(svogi_${folder} INTERFACE)
    set(scope INTERFACE)
  else()
    add_library(svogi_${folder} STATIC ${sources})
    set(scope PUBLIC)
    svogi_target_defaults(svogi_${folder})
  endif()
  target_include_directories(svogi_${folder} ${scope} engine shaders)
  foreach(dep IN LISTS SVOGI_LAYER_${folder})
    target_link_libraries(svogi_${folder} ${scope} svogi_${dep})
  endforeach()
  target_link_libraries(svogi_${folder} ${scope} ${ARGN})
endfunction()

# GL-free core: scene import, octree facts, CPU references. The sanitizer build covers exactly this.
svogi_folder(settings glm::glm)
svogi_folder(scene glm::glm spdlog::spdlog svogi_thirdparty Threads::Threads)
target_compile_definitions(svogi_scene PUBLIC GLM_FORCE_XYZW_ONLY GLM_ENABLE_EXPERIMENTAL
  SVOGI_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
svogi_folder(octree)
svogi_folder(cpu)
add_library(svogi_core INTERFACE)
target_link_libraries(svogi_core INTERFACE svogi_scene svogi_octree svogi_cpu)

if(NOT SVOGI_SANITIZE)
  svogi_folder(gl PkgConfig::EPOXY)
  target_compile_definitions(svogi_gl PUBLIC SVOGI_SOURCE_SHADER_DIR="${CMAKE_SOURCE_DIR}/shaders")
  svogi_folder(platform PkgConfig::GLFW)
  svogi_folder(ui svogi_imgui)
  svogi_folder(resources)
  svogi_folder(render)
  svogi_folder(voxel)
  svogi_folder(gi)
  svogi_folder(frame)
  add_library(svogi_engine INTERFACE)
  target_link_libraries(svogi_engine INTERFACE svogi_frame nlohmann_json::nlohmann_json)

  file(GLOB SVOGI_APP_SOURCES CONFIGURE_DEPENDS engine/app/*.cpp)
  add_executable(svogi ${SVOGI_APP_SOURCES})
  target_link_libraries(svogi PRIVATE svogi_engine CLI11::CLI11)
  svogi_target_defaults(svogi)
endif()

if(SVOGI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
