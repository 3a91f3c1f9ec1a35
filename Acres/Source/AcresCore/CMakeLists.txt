# AcresCore: the engine-free model. Standard C++ and nlohmann-json only; no engine header, ever
# (the test EngineFree.NoEngineHeader greps these folders).
add_library(AcresCore STATIC
  Private/AcresConfig.cpp
  Private/AcresContactLaws.cpp
  Private/AcresDriveline.cpp
  Private/AcresEngineAdapter.cpp
  Private/AcresEngineBoundary.cpp
  Private/AcresFarmRuntime.cpp
  Private/AcresFileIO.cpp
  Private/AcresMapConfig.cpp
  Private/AcresRouteFollower.cpp
  Private/AcresRutMap.cpp
  Private/AcresSessionLog.cpp
  Private/AcresSettling.cpp
  Private/AcresSimModel.cpp
  Private/AcresSoilModel.cpp
  Private/AcresSurfaceMap.cpp
  Private/AcresVehicleRuntime.cpp
  Private/AcresVehicleStep.cpp
  Private/AcresWheelGround.cpp
  Private/AcresWheelLoad.cpp
  Private/Platform/AcresPlatformFilePosix.cpp   # compiles to nothing on Windows
  Private/Platform/AcresPlatformFileWindows.cpp # compiles to nothing elsewhere
)
target_include_directories(AcresCore PUBLIC Public)
target_link_libraries(AcresCore PRIVATE acres_warnings nlohmann_json::nlohmann_json)
