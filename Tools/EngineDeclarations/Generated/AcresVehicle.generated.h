// AcresVehicle.generated.h (stand-in): what UnrealHeaderTool generates for AcresVehicle.h, reduced to what the
// compiler needs here: GENERATED_BODY() declares Super, the base class, and StaticClass.
#pragma once

#undef ACRES_GENERATED_BODY_STANDIN
#define ACRES_GENERATED_BODY_STANDIN                                                                                 \
public:                                                                                                              \
    using Super = APawn;                                                                                             \
    static UClass* StaticClass();                                                                                    \
                                                                                                                     \
private:
