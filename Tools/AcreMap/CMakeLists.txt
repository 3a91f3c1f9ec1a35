# Tools/AcreMap: the generator of the stand-in ACRE map. The shipped Content/Simulation/ACRE files are its output
# (test AcreMap.ShippedContentIsTheGeneratorOutput).
add_library(AcreMap STATIC AcreMap.cpp)
target_include_directories(AcreMap PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(AcreMap PUBLIC AcresCore PRIVATE nlohmann_json::nlohmann_json acres_warnings)
add_executable(acre_map_generator AcreMapGenerator.cpp)
target_link_libraries(acre_map_generator PRIVATE AcreMap acres_warnings)
