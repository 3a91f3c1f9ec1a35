# Acres terramechanics: the engine-free core (AcresCore) and the tools that test and drive it.
cmake_minimum_required(VERSION 3.20)
project(Acres VERSION 0.13.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(ACRES_WERROR "Treat warnings as errors in project code" ON)
option(ACRES_BUILD_TESTS "Build physics_tests" ON)
option(ACRES_BUILD_TOOLS "Build the terramechanics command-line tool" ON)
option(ACRES_BUILD_BENCH "Build terramechanics_bench (needs Google Benchmark)" ON)
option(ACRES_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(ACRES_BUILD_PAWN_CHECK "Compile the Unreal pawn against Tools/EngineDeclarations (syntax check)" ON)
option(ACRES_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ACRES_BUILD_PYTHON "Build the Python module acres into build/python (needs pybind11-dev)" ON)
option(ACRES_WINDOWS_TESTS "The windows preset: the core and its tests for MinGW-w64, run under Wine" OFF)
option(ACRES_TSAN "The tsan preset: the core and the snapshot's thread test under ThreadSanitizer" OFF)
option(ACRES_PCH "Precompile GoogleTest and the standard headers for physics_tests" ON)
if(ACRES_TSAN)
  include(Tools/Terramechanics/cmake/TsanTests.cmake) # the core and one test file only
  return()
endif()
if(ACRES_WINDOWS_TESTS)
  include(Tools/Terramechanics/cmake/WindowsTests.cmake) # the core and the core's tests only (no CLI, no tools)
  return()
endif()

find_package(nlohmann_json 3.9 REQUIRED)
find_package(fmt REQUIRED)

# Warnings for project code only: an interface target that every project target links.
add_library(acres_warnings INTERFACE)
target_compile_options(acres_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${ACRES_WERROR}>:-Werror>)
if(ACRES_SANITIZE OR ACRES_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(ACRES_BUILD_FUZZERS)
  # The libraries take the fuzzer's coverage instrumentation; the targets add -fsanitize=fuzzer (the main).
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

if(ACRES_BUILD_PYTHON AND NOT ACRES_SANITIZE AND NOT ACRES_BUILD_FUZZERS)
  # The Python module links the static libraries into a shared object: position-independent code, without
  # semantic interposition so that the compiler inlines as it does for the executables.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-fno-semantic-interposition)
  endif()
endif()
if(ACRES_BUILD_TESTS)
  enable_testing() # physics_tests' tests are CTest tests (Tools/Terramechanics/CMakeLists.txt)
endif()

add_subdirectory(Acres/Source/AcresCore)
add_subdirectory(Tools/AcreMap)
add_subdirectory(Tools/Terramechanics)
if(ACRES_BUILD_PYTHON AND NOT ACRES_SANITIZE AND NOT ACRES_BUILD_FUZZERS)
  add_subdirectory(Tools/Python)
endif()
if(ACRES_BUILD_PAWN_CHECK)
  add_subdirectory(Tools/EngineDeclarations)
endif()
