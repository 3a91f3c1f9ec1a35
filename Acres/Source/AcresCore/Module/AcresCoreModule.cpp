// AcresCoreModule.cpp: the AcresCore module's implementation for UnrealBuildTool. The only engine include under
// Acres/Source/AcresCore (the test EngineFree.NoEngineHeader allows this folder alone); CMake does not compile it
// except in the pawn's syntax check against Tools/EngineDeclarations.
#include "Modules/ModuleManager.h"

IMPLEMENT_MODULE(FDefaultModuleImpl, AcresCore)
