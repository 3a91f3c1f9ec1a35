// Acres.Build.cs: the game module. It links the engine-free core (AcresCore) and binds it to the engine; the pawn
// here is glue only: every decision is a call into the core (Acres/Source/AcresCore).
using UnrealBuildTool;

public class Acres : ModuleRules
{
    public Acres(ReadOnlyTargetRules Target) : base(Target)
    {
        PCHUsage = PCHUsageMode.UseExplicitOrSharedPCHs;
        CppStandard = CppStandardVersion.Cpp20;
        PublicDependencyModuleNames.AddRange(new string[] { "Core", "CoreUObject", "Engine", "InputCore", "ChaosVehicles" });
        // The engine-free core: its Public headers and its sources compiled into this module.
        PublicIncludePaths.Add(System.IO.Path.Combine(ModuleDirectory, "..", "AcresCore", "Public"));
        PrivateIncludePaths.Add(System.IO.Path.Combine(ModuleDirectory, "..", "AcresCore", "Private"));
        // nlohmann-json for the loaders of the core (header-only).
        PublicDefinitions.Add("ACRES_WITH_ENGINE=1");
    }
}
