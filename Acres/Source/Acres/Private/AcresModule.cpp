// AcresModule.cpp: the Acres module's implementation for UnrealBuildTool.
#include "Modules/ModuleManager.h"

IMPLEMENT_MODULE(FDefaultModuleImpl, Acres)
