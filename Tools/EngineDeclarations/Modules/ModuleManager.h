// Modules/ModuleManager.h (stand-in, declarations only; see CoreMinimal.h).
#pragma once

class IModuleInterface
{
public:
    virtual ~IModuleInterface();
    virtual void StartupModule();
    virtual void ShutdownModule();
};
class FDefaultModuleImpl : public IModuleInterface
{
};
// The real macro defines the module's entry point; the stand-in declares it.
#define IMPLEMENT_MODULE(ModuleImplClass, ModuleName)                                                                \
    extern "C" IModuleInterface* InitializeModule_##ModuleName();                                                    \
    static_assert(sizeof(ModuleImplClass) > 0, #ModuleImplClass " is a complete type");
