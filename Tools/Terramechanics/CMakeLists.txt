# Tools/Terramechanics: the test suite, the command-line tool, the benchmarks and the fuzzers.
# Every binary links the same AcresCore as the game.
find_package(CLI11 REQUIRED)

# The git commit of the checkout, written at every build (touched only when it changes): --version, CSV metadata.
add_custom_target(acres_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/GitCommit.cpp
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${CMAKE_CURRENT_BINARY_DIR}/GitCommit.cpp
  COMMENT "git commit for --version")

# Shared by the tools and the tests: JSON writers of the model outputs, the soil library copy.
add_library(TerramechanicsTooling STATIC
  ${CMAKE_CURRENT_BINARY_DIR}/GitCommit.cpp
  DrawbarRun.cpp
  DriveHost.cpp
  FarmMapPlot.cpp
  LargePages.cpp
  OptionChecks.cpp
  OutputTargets.cpp
  Plot.cpp
  SoilLibraryFile.cpp
  SweepGrid.cpp
  ToolConfig.cpp
  TyreRun.cpp
  VehicleBench.cpp
  Version.cpp
)
add_dependencies(TerramechanicsTooling acres_git_commit)
target_include_directories(TerramechanicsTooling PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(TerramechanicsTooling PUBLIC AcresCore AcreMap nlohmann_json::nlohmann_json fmt::fmt PRIVATE acres_warnings)
target_compile_definitions(TerramechanicsTooling PUBLIC ACRES_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PRIVATE ACRES_VERSION="${PROJECT_VERSION}")

# The Bullet host (drive --engine bullet): Debian's libbullet-dev in double precision (BulletConfig-float64.cmake).
# Only the tool and the tests link it; the core, the Windows and unity builds and the plugin never need it.
if(ACRES_BUILD_TESTS OR ACRES_BUILD_TOOLS)
  find_package(Bullet REQUIRED CONFIGS BulletConfig-float64.cmake)
  add_library(TerramechanicsBullet STATIC BulletHost.cpp)
  target_include_directories(TerramechanicsBullet SYSTEM PRIVATE ${BULLET_ROOT_DIR}/${BULLET_INCLUDE_DIR})
  target_compile_definitions(TerramechanicsBullet PRIVATE BT_USE_DOUBLE_PRECISION)
  target_link_directories(TerramechanicsBullet PUBLIC ${BULLET_ROOT_DIR}/${BULLET_LIBRARY_DIRS})
  target_link_libraries(TerramechanicsBullet PUBLIC TerramechanicsTooling BulletDynamics-float64 BulletCollision-float64
    LinearMath-float64 PRIVATE acres_warnings)
endif()

if(ACRES_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_executable(physics_tests
    physics_tests.cpp
    TestShards.cpp
    Tests/AcreMapTests.cpp
    Tests/AcresConfigTests.cpp
    Tests/AcresContactLawsTests.cpp
    Tests/AcresDrivelineTests.cpp
    Tests/AcresEngineAdapterTests.cpp
    Tests/AcresEngineBoundaryTests.cpp
    Tests/BulletHostTests.cpp
    Tests/AcresFarmRuntimeTests.cpp
    Tests/AcresFileIOTests.cpp
    Tests/AcresMapConfigTests.cpp
    Tests/AcresSessionLogTests.cpp
    Tests/AcresSettlingTests.cpp
    Tests/AcresRouteFollowerTests.cpp
    Tests/AcresRutMapTests.cpp
    Tests/AcresSimModelTests.cpp
    Tests/AcresSoilModelTests.cpp
    Tests/AcresSurfaceMapTests.cpp
    Tests/AcresVehicleRuntimeTests.cpp
    Tests/AcresVehicleStepTests.cpp
    Tests/AcresWheelGroundTests.cpp
    Tests/AcresWheelLoadTests.cpp
    Tests/CliTests.cpp
    Tests/CliOptionTests.cpp
    Tests/CliOptionCoverageTests.cpp
    Tests/DeterminismTests.cpp
    Tests/DriveCommandTests.cpp
    Tests/LawCoverageTests.cpp
    Tests/LayoutTests.cpp
    Tests/DrawbarGroundTests.cpp
    Tests/DrawbarSettlingTests.cpp
    Tests/DriveHostTests.cpp
    Tests/HostileInputTests.cpp
    Tests/SweepTests.cpp
    Tests/VehicleBenchTests.cpp
    Tests/LegacySoilLimitTests.cpp
    Tests/MenuSoilTests.cpp
    Tests/OptionChecksTests.cpp
    Tests/PawnCoreTests.cpp
    Tests/RainContinuityTests.cpp
    Tests/SnapshotThreadTests.cpp
    Tests/SoilLibraryFileTests.cpp
    Tests/VerificationFigureTests.cpp
  )
  target_link_libraries(physics_tests PRIVATE TerramechanicsTooling TerramechanicsBullet GTest::gtest fmt::fmt acres_warnings)
  # The fast step's kernels (AcresVehicleStepFast.h), checked against the laws.
  target_include_directories(physics_tests PRIVATE ${PROJECT_SOURCE_DIR}/Acres/Source/AcresCore/Private)
  # Precompiled: GoogleTest and the standard headers every test file parses (Docs/Testing.md, "CI"). The same
  # machine code; only the parse is shared. -DACRES_PCH=OFF builds without.
  if(ACRES_PCH)
    target_precompile_headers(physics_tests PRIVATE <gtest/gtest.h> <array> <cmath> <cstdint> <filesystem> <map>
      <span> <string> <vector>)
  endif()
  set(Toolchain "${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}-${CMAKE_BUILD_TYPE}")
  if(ACRES_SANITIZE)
    string(APPEND Toolchain "-asan")
  endif()
  target_compile_definitions(physics_tests PRIVATE ACRES_TOOLCHAIN="${Toolchain}")
  # Every test is a CTest test too (ctest --preset default, ctest -R Suite): listed at build time, run one by one.
  include(GoogleTest)
  gtest_discover_tests(physics_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endif()

if(ACRES_BUILD_TOOLS)
  # The subcommands and the tool's entry point (ToolMain.h): the tool's main() and the in-process CLI tests.
  add_library(TerramechanicsCommands STATIC
    ToolMain.cpp
    Commands/CalibrateCommand.cpp
    Commands/EngineOptions.cpp
    Commands/DrawbarCommand.cpp
    Commands/DriveCommand.cpp
    Commands/SoilCommands.cpp
    Commands/SweepCommand.cpp
    Commands/TyreCommands.cpp
  )
  target_link_libraries(TerramechanicsCommands PUBLIC TerramechanicsTooling TerramechanicsBullet CLI11::CLI11 fmt::fmt
    PRIVATE acres_warnings)
  add_executable(terramechanics terramechanics.cpp)
  target_link_libraries(terramechanics PRIVATE TerramechanicsCommands acres_warnings)
endif()

if(ACRES_BUILD_TESTS AND ACRES_BUILD_TOOLS)
  # The command-line tests run the tool's entry point in-process (TestSupport.h's RunToolInProcess), and a few
  # start the tool that this build made (the exit status of a real process, its files).
  target_link_libraries(physics_tests PRIVATE TerramechanicsCommands)
  target_compile_definitions(physics_tests PRIVATE ACRES_TOOL_IN_PROCESS=1)
  add_dependencies(physics_tests terramechanics)
  target_compile_definitions(physics_tests PRIVATE TERRAMECHANICS_BIN="$<TARGET_FILE:terramechanics>"
    ACRES_PROJECT_VERSION="${PROJECT_VERSION}")
endif()

if(ACRES_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(terramechanics_bench terramechanics_bench.cpp)
    target_link_libraries(terramechanics_bench PRIVATE TerramechanicsTooling benchmark::benchmark acres_warnings)
  else()
    message(STATUS "Google Benchmark not found (libbenchmark-dev): terramechanics_bench is not built")
  endif()
endif()

if(ACRES_BUILD_FUZZERS)
  # libFuzzer targets (clang only): cmake --preset fuzz && cmake --build --preset fuzz
  foreach(Target config soil_library surface_polygons u8_grid farm_state sweep_spec shard_header route)
    string(REPLACE "_" ";" Parts ${Target})
    set(Function "")
    foreach(Part ${Parts})
      string(SUBSTRING ${Part} 0 1 First)
      string(TOUPPER ${First} First)
      string(SUBSTRING ${Part} 1 -1 Rest)
      string(APPEND Function ${First}${Rest})
    endforeach()
    if(Target STREQUAL "u8_grid")
      set(Function "U8Grid")
    endif()
    add_executable(fuzz_${Target} Fuzz/FuzzLoaders.cpp)
    target_compile_definitions(fuzz_${Target} PRIVATE ACRES_FUZZ_TARGET=Fuzz${Function})
    target_compile_options(fuzz_${Target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${Target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${Target} PRIVATE TerramechanicsTooling)
  endforeach()
  add_executable(fuzz_model Fuzz/FuzzModel.cpp)
  target_compile_options(fuzz_model PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_model PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_model PRIVATE AcresCore)
  target_include_directories(fuzz_model PRIVATE ${PROJECT_SOURCE_DIR}/Acres/Source/AcresCore/Private)
endif()
