// AcresCore.Build.cs: the engine-free core as an Unreal module. UnrealBuildTool compiles every .cpp under this folder:
// Private/*.cpp (the model, the same files CMakeLists.txt compiles for the tools and tests), Private/Platform/ (the
// file layer's POSIX and Windows files; each compiles to nothing on the other platform) and Module/ (the module's
// IMPLEMENT_MODULE, the only file here that includes an engine header). The sources compile as one unit too
// (UnrealBuildTool's unity build; CMake's `unity` preset checks it), so no bUseUnity = false. The loaders throw and catch
// nlohmann::json exceptions, so exceptions are on. nlohmann-json comes from the NlohmannJson ThirdParty module, the
// plugin's own copy of the header (Acres/Source/ThirdParty/NlohmannJson/NlohmannJson.Build.cs; Docs/Engine.md).
using UnrealBuildTool;

public class AcresCore : ModuleRules
{
    public AcresCore(ReadOnlyTargetRules Target) : base(Target)
    {
        PCHUsage = PCHUsageMode.NoPCHs;          // plain C++: no engine PCH in the core's files
        CppStandard = CppStandardVersion.Cpp20;
        bEnableExceptions = true;                // AcresConfig.cpp and the loaders catch nlohmann::json exceptions
        bUseRTTI = false;
        PublicIncludePaths.Add(System.IO.Path.Combine(ModuleDirectory, "Public"));
        PrivateIncludePaths.Add(System.IO.Path.Combine(ModuleDirectory, "Private"));
        PublicDependencyModuleNames.Add("Core");  // Module/AcresCoreModule.cpp: IMPLEMENT_MODULE only
        PrivateDependencyModuleNames.Add("NlohmannJson");
        // The core's code is warning-clean under -Wall -Wextra -Wshadow -Wconversion (CMake); keep the engine's
        // shadowing check as an error too.
        ShadowVariableWarningLevel = WarningLevel.Error;
    }
}
