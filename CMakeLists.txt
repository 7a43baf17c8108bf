cmake_minimum_required(VERSION 3.16)
project(throwkit VERSION 0.1.0 LANGUAGES CXX)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

option(BUILD_TESTS "Build the GoogleTest suite" ON)
option(BUILD_BENCHMARK "Build the Google Benchmark binaries" ON)
option(BUILD_CLI "Build the throwkit command-line tool" ON)
option(THROWKIT_NATIVE "Compile for this machine's CPU (-march=native); off for portable binaries" ON)
set(THROWKIT_SANITIZE "" CACHE STRING "Sanitizer build: empty, address (ASan+UBSan) or thread")
option(THROWKIT_FUZZ "Build the libFuzzer targets of tests/fuzz/ (clang; ASan+UBSan on every library)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

if(THROWKIT_NATIVE)
  add_compile_options(-march=native)
endif()
if(THROWKIT_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
elseif(THROWKIT_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(THROWKIT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "THROWKIT_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(tinyxml2 REQUIRED)
find_package(Threads REQUIRED)

# Warnings for our own code only, as Ruckig does it (an INTERFACE target, never exported).
add_library(throwkit_warnings INTERFACE)
# -Wno-array-bounds: GCC 12 reports false positives inside Eigen with AVX-512.
target_compile_options(throwkit_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-array-bounds)

# Where the shipped robot models live in the build tree and once installed.
set(THROWKIT_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/robots")
set(THROWKIT_INSTALL_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/throwkit/robots")

# Developers working on one module can leave others out of a build tree: -DTHROWKIT_EXCLUDE="srm;collision".
set(THROWKIT_EXCLUDE "" CACHE STRING "Library folders to leave out of this build tree (development only)")
set(THROWKIT_LIBRARIES robots)
add_subdirectory(robots)
foreach(lib walking collision srm ik planners)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt" AND NOT lib IN_LIST THROWKIT_EXCLUDE)
    add_subdirectory(${lib})
    list(APPEND THROWKIT_LIBRARIES ${lib})
  endif()
endforeach()

if(BUILD_CLI)
  find_package(CLI11 REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_subdirectory(cli)
endif()

if(BUILD_TESTS OR THROWKIT_FUZZ)
  enable_testing()
endif()
if(BUILD_TESTS OR BUILD_BENCHMARK)
  # THROWKIT_SOURCE_DIR, THROWKIT_BINARY_DIR, THROWKIT_SHARED_DIR for tests and benchmarks (cmake/throwkit_paths.hpp).
  set(THROWKIT_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH "The shared/ folder beside the checkout (third-party models)")
  configure_file(cmake/throwkit_paths.cpp.in ${PROJECT_BINARY_DIR}/throwkit_paths.cpp @ONLY)
  add_library(throwkit_paths STATIC ${PROJECT_BINARY_DIR}/throwkit_paths.cpp)
  target_compile_options(throwkit_paths INTERFACE "SHELL:-include ${PROJECT_SOURCE_DIR}/cmake/throwkit_paths.hpp")
endif()
if(BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(THROWKIT_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(BUILD_BENCHMARK)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()

# Installed package config: find_package(throwkit) gives throwkit::robots, throwkit::collision, ...
install(EXPORT throwkit-targets NAMESPACE throwkit:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/throwkit)
configure_package_config_file(cmake/throwkit-config.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/throwkit-config.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/throwkit)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/throwkit-config-version.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/throwkit-config.cmake ${CMAKE_CURRENT_BINARY_DIR}/throwkit-config-version.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/throwkit)
install(DIRECTORY robots/hubo_khr4 DESTINATION ${CMAKE_INSTALL_DATADIR}/throwkit/robots)
