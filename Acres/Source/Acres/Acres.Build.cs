// Acres.Build.cs: the game module of the Acres plugin: the vehicle pawn, glue only. Every decision is a call into the
// engine-free core, the AcresCore module (Acres/Source/AcresCore); the engine calls it makes are listed in
// Docs/Engine.md.
using UnrealBuildTool;

public class Acres : ModuleRules
{
    public Acres(ReadOnlyTargetRules Target) : base(Target)
    {
        PCHUsage = PCHUsageMode.UseExplicitOrSharedPCHs;
        CppStandard = CppStandardVersion.Cpp20;
        bEnableExceptions = true; // the core's headers hold std types whose functions may throw (std::bad_alloc)
        PublicDependencyModuleNames.AddRange(new string[] { "Core", "CoreUObject", "Engine", "InputCore", "PhysicsCore",
                                                            "Chaos", "AcresCore" });
    }
}
