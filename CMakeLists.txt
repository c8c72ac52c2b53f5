cmake_minimum_required(VERSION 3.20)
project(avt_studio LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
# Asserts guard internal invariants, so they stay on in every build type.
foreach(config RELEASE RELWITHDEBINFO MINSIZEREL)
  string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
# The static libraries also go into shared modules (the LibTorch module, agents/dqn/torch_module.h).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# First-party code builds clean with warnings on; CI makes them errors (AVT_WERROR, set by
# the Makefile's test target). Third-party headers come in as SYSTEM and stay quiet.
# -Wno-restrict: GCC 12 reports false positives inside std::string's operator+ (GCC bug 105329).
option(AVT_WERROR "Treat warnings in first-party code as errors" OFF)
set(AVT_WARNINGS -Wall -Wextra -Wshadow)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND AVT_WARNINGS -Wno-restrict)  # clang (the sanitizer build) has no such warning
endif()
if(AVT_WERROR)
  list(APPEND AVT_WARNINGS -Werror)
endif()

# Sanitizer builds (make test-sanitize, scripts/sanitize.sh): AddressSanitizer and
# UndefinedBehaviorSanitizer on every first-party target, any UB fatal. AVT_FUZZ adds the
# libFuzzer harnesses of tests/fuzz (clang only) and coverage for them.
option(AVT_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(AVT_FUZZ "Build the libFuzzer harnesses (clang; implies AVT_SANITIZE)" OFF)
if(AVT_SANITIZE OR AVT_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(AVT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "AVT_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# Unity builds: the engine, agent, LibTorch-module and app libraries (not the studio's UI
# library, whose sources define GLFW macros) each compile as a few files that include up to 8 of
# their sources, so Eigen, OpenCV, nlohmann::json and CLI11 are parsed once per batch instead of
# once per source. It roughly halves the CPU time of `make demo`'s build (README, "Two commands";
# GCC's precompiled headers were measured and were slower). Tests are not batched. The
# sanitizer build (scripts/sanitize.sh) sets AVT_UNITY=OFF, so CI still compiles every source
# on its own, with only the headers it includes.
option(AVT_UNITY "Compile first-party libraries as unity batches" ON)
function(avt_unity_build target)
  if(AVT_UNITY)
    set_target_properties(${target} PROPERTIES UNITY_BUILD ON)
  endif()
endfunction()

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Bullet REQUIRED)
find_package(assimp REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio tracking)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# EGL's headers (libegl-dev): the default headless GL, opened at run time (engine/render/gl_backend.h).
pkg_check_modules(EGL REQUIRED egl)
# LibTorch (Debian's libtorch-dev, CPU). Linked only by targets that run a Q-network: its
# headers are included only from agents/dqn/*.cpp and the tests of those files.
find_package(Torch REQUIRED)

# The Python package (python/) and its tests: Debian's interpreter is preferred over any other
# python3 on PATH, since its numpy, pybind11 and pytest are the ones scripts/setup.sh installs.
if(EXISTS /usr/bin/python3 AND NOT Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module REQUIRED)
find_package(pybind11 CONFIG REQUIRED)

# Paths the binaries need at run time: the asset library and the scenes folder.
set(AVT_SOURCE_DIR ${CMAKE_SOURCE_DIR})

# The asset generator is only needed to regenerate assets/targets (committed output).
option(AVT_BUILD_ASSET_GENERATOR "Build assets/generator (and test that it reproduces assets/)" ON)
if(AVT_BUILD_ASSET_GENERATOR)
  add_subdirectory(assets/generator)
endif()
add_subdirectory(engine)
add_subdirectory(agents)
add_subdirectory(app)
# The interpreter is not built with ASan, so it cannot load a sanitized module.
if(NOT AVT_SANITIZE AND NOT AVT_FUZZ)
  add_subdirectory(python)
endif()

enable_testing()
add_subdirectory(tests)
