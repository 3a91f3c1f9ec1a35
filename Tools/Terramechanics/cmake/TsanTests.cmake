# TsanTests.cmake: the `tsan` preset's build (ACRES_TSAN): the core and the snapshot's thread test
# (Tests/SnapshotThreadTests.cpp) under ThreadSanitizer, as acres_tsan_tests. Small on purpose: .ci/run builds and
# runs it; a data race between the runtime's step and the game thread's snapshot read fails it.
find_package(nlohmann_json 3.9 REQUIRED)
find_package(GTest REQUIRED)
find_package(Threads REQUIRED)

add_library(acres_warnings INTERFACE)
target_compile_options(acres_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  $<$<BOOL:${ACRES_WERROR}>:-Werror>)
add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
add_link_options(-fsanitize=thread)

add_subdirectory(Acres/Source/AcresCore)
add_executable(acres_tsan_tests Tools/Terramechanics/Tests/SnapshotThreadTests.cpp)
target_link_libraries(acres_tsan_tests PRIVATE AcresCore GTest::gtest GTest::gtest_main Threads::Threads acres_warnings)
