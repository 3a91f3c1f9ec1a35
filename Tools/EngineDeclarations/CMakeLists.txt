# The pawn's syntax check: the Unreal module sources (the pawn and the two IMPLEMENT_MODULE files) compiled against
# the declaration-only engine stand-ins in this folder. An object library in the default build: compiled, never
# linked (nothing here is defined). A change of the core's API that breaks the pawn fails this target, and so the
# README's build and CI.
add_library(AcresPawnSyntax OBJECT
  ${PROJECT_SOURCE_DIR}/Acres/Source/Acres/Private/AcresGameMode.cpp
  ${PROJECT_SOURCE_DIR}/Acres/Source/Acres/Private/AcresVehicle.cpp
  ${PROJECT_SOURCE_DIR}/Acres/Source/Acres/Private/AcresModule.cpp
  ${PROJECT_SOURCE_DIR}/Acres/Source/AcresCore/Module/AcresCoreModule.cpp
)
target_include_directories(AcresPawnSyntax PRIVATE
  ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/Generated
  ${PROJECT_SOURCE_DIR}/Acres/Source/Acres/Public
)
# UnrealBuildTool defines <MODULE>_API per module; exported symbols need nothing here.
target_compile_definitions(AcresPawnSyntax PRIVATE ACRES_API=)
target_link_libraries(AcresPawnSyntax PRIVATE AcresCore acres_warnings)
