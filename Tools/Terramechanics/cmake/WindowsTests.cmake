# WindowsTests.cmake: the `windows` preset's build (ACRES_WINDOWS_TESTS, toolchain cmake/mingw-w64.cmake): the core
# and the core's tests that start no CLI, as physics_tests_windows.exe, run under Wine by
# Tools/Terramechanics/windows_tests.sh. The host's packages are not linked: GoogleTest is built from Debian's
# source (/usr/src/googletest), and nlohmann-json (header-only) is a copy of its nlohmann/ folder in the build tree,
# the only include path it adds (never all of /usr/include).
set(ACRES_GTEST_SOURCE /usr/src/googletest CACHE PATH "GoogleTest sources (Debian's googletest package)")
set(ACRES_JSON_HEADERS /usr/include/nlohmann CACHE PATH "nlohmann-json's headers (Debian's nlohmann-json3-dev)")
if(NOT EXISTS ${ACRES_GTEST_SOURCE}/CMakeLists.txt)
  message(FATAL_ERROR "windows preset: no GoogleTest sources in ${ACRES_GTEST_SOURCE} (apt-get install googletest)")
endif()
if(NOT EXISTS ${ACRES_JSON_HEADERS}/json.hpp)
  message(FATAL_ERROR "windows preset: no nlohmann/json.hpp in ${ACRES_JSON_HEADERS} (apt-get install nlohmann-json3-dev)")
endif()

set(JsonCopy ${CMAKE_BINARY_DIR}/nlohmann-json/include)
file(COPY ${ACRES_JSON_HEADERS} DESTINATION ${JsonCopy})
add_library(nlohmann_json::nlohmann_json INTERFACE IMPORTED)
target_include_directories(nlohmann_json::nlohmann_json SYSTEM INTERFACE ${JsonCopy})

add_library(acres_warnings INTERFACE)
target_compile_options(acres_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${ACRES_WERROR}>:-Werror>)

set(INSTALL_GTEST OFF CACHE BOOL "" FORCE)
set(BUILD_GMOCK OFF CACHE BOOL "" FORCE)
set(gtest_disable_pthreads OFF CACHE BOOL "" FORCE)
add_subdirectory(${ACRES_GTEST_SOURCE} ${CMAKE_BINARY_DIR}/googletest EXCLUDE_FROM_ALL)

add_subdirectory(Acres/Source/AcresCore)
add_subdirectory(Tools/AcreMap)

set(Tests ${PROJECT_SOURCE_DIR}/Tools/Terramechanics/Tests)
add_executable(physics_tests_windows
  ${Tests}/AcreMapTests.cpp
  ${Tests}/AcresConfigTests.cpp
  ${Tests}/AcresContactLawsTests.cpp
  ${Tests}/AcresDrivelineTests.cpp
  ${Tests}/AcresEngineBoundaryTests.cpp
  ${Tests}/AcresFileIOTests.cpp
  ${Tests}/AcresMapConfigTests.cpp
  ${Tests}/AcresRutMapTests.cpp
  ${Tests}/AcresSettlingTests.cpp
  ${Tests}/AcresSimModelTests.cpp
  ${Tests}/AcresSoilModelTests.cpp
  ${Tests}/AcresSurfaceMapTests.cpp
  ${Tests}/AcresWheelGroundTests.cpp
  ${Tests}/AcresWheelLoadTests.cpp
)
target_include_directories(physics_tests_windows PRIVATE ${PROJECT_SOURCE_DIR}/Tools/Terramechanics
  ${PROJECT_SOURCE_DIR}/Acres/Source/AcresCore/Private)
target_compile_definitions(physics_tests_windows PRIVATE ACRES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(physics_tests_windows PRIVATE AcresCore AcreMap nlohmann_json::nlohmann_json gtest gtest_main
  acres_warnings)
