// AcresVehicle.cpp: the pawn. The only file of the game that converts between the engine and the core
// (AcresEngineBoundary.h); everything else is a call into the core.
#include "AcresVehicle.h"

#include "AcresEngineBoundary.h"
#include "Misc/CommandLine.h"
#include "Misc/Paths.h"

AAcresVehiclePawn::AAcresVehiclePawn() { PrimaryActorTick.bCanEverTick = true; }

void AAcresVehiclePawn::BeginPlay()
{
    Super::BeginPlay();
    // -VehicleConfig=, -VehicleSoilClass=, -VehicleSurface=, -VehicleSoilTexture= (spec, "Command-Line Options").
    FString ConfigPath = FPaths::ProjectContentDir() / TEXT("Simulation/tractor.json");
    FParse::Value(FCommandLine::Get(), TEXT("-VehicleConfig="), ConfigPath);
    const Acres::FConfigResult Loaded = Acres::LoadVehicleConfig(TCHAR_TO_UTF8(*ConfigPath));
    if (!Loaded.Config)
    {
        UE_LOG(LogTemp, Error, TEXT("%s"), UTF8_TO_TCHAR(Loaded.ErrorText().c_str()));
        return;
    }
    Config = *Loaded.Config;
    std::vector<std::string> Errors;
    Acres::LoadMapFiles(TCHAR_TO_UTF8(*(FPaths::ProjectContentDir() / TEXT("Simulation/ACRE"))), Map, Errors);
    for (const std::string& E : Errors)
        UE_LOG(LogTemp, Warning, TEXT("%s"), UTF8_TO_TCHAR(E.c_str()));

    FString Value;
    Acres::FGroundOptions Options;
    if (FParse::Value(FCommandLine::Get(), TEXT("-VehicleSoilClass="), Value))
        Options.OptionClass = TCHAR_TO_UTF8(*Value);
    if (FParse::Value(FCommandLine::Get(), TEXT("-VehicleSoilTexture="), Value))
        Options.OptionTexture = Acres::ParseSoilTexture(TCHAR_TO_UTF8(*Value));
    if (FParse::Value(FCommandLine::Get(), TEXT("-VehicleSurface="), Value))
    {
        std::string Error;
        if (const auto Choice = Acres::SurfaceChoiceForName(Config, TCHAR_TO_UTF8(*Value), Error))
            Options.Choice = *Choice;
        else
            UE_LOG(LogTemp, Error, TEXT("%s"), UTF8_TO_TCHAR(Error.c_str()));
    }
    Ground = Acres::MakeGroundContext(Config, Map, Farm, &OwnRuts, Options);
    Wheels = Acres::MakeVehicleWheels(Config.Vehicle);
}

Acres::FSurfaceSelection AAcresVehiclePawn::SampleSurface(const FVector& ContactPointCm) const
{
    const Acres::FCoreVector P = Acres::ToCore({ContactPointCm.X, ContactPointCm.Y, ContactPointCm.Z});
    return Acres::SampleSurface(Config, Ground.Choice, Ground.Source, P.X, P.Y);
}

const Acres::FSoilClass* AAcresVehiclePawn::SoilLibraryClassAt(const FVector& ContactPointCm) const
{
    const Acres::FCoreVector P = Acres::ToCore({ContactPointCm.X, ContactPointCm.Y, ContactPointCm.Z});
    return Acres::SoilLibraryClassAt(Ground.Soil, P.X, P.Y).Class;
}

TOptional<Acres::ESoilTexture> AAcresVehiclePawn::SoilTextureAt(const FVector& ContactPointCm) const
{
    const Acres::FCoreVector P = Acres::ToCore({ContactPointCm.X, ContactPointCm.Y, ContactPointCm.Z});
    const auto T = Acres::SoilTextureAt(Ground.Soil, P.X, P.Y);
    return T ? TOptional<Acres::ESoilTexture>(*T) : TOptional<Acres::ESoilTexture>();
}

void AAcresVehiclePawn::SelectSurfaceKey(int32 Key)
{
    if (const auto Choice = Acres::SurfaceChoiceForKey(Key))
        Ground.Choice = *Choice;
}

void AAcresVehiclePawn::SetupPlayerInputComponent(UInputComponent* Input)
{
    Super::SetupPlayerInputComponent(Input);
    // Keys 0 (mapped) to 6 (templates 0 .. 5): each binds to SelectSurfaceKey with its number.
}

void AAcresVehiclePawn::Tick(float DeltaSeconds) { Super::Tick(DeltaSeconds); }

void AAcresVehiclePawn::AsyncPhysicsStep(float DtSeconds)
{
    // Per wheel: the engine's contact and suspension, converted at the boundary; the ground from the core; the
    // wheel step in the core; the forces back through the boundary. The chassis integration is the engine's.
    Acres::FWheelStepInput In;
    In.DtS = DtSeconds;
    In.Controls = Controls;
    for (int32 I = 0; I < Acres::WheelCount && I < WheelContactCm.Num(); ++I)
    {
        const Acres::FCoreVector P = Acres::ToCore({WheelContactCm[I].X, WheelContactCm[I].Y, WheelContactCm[I].Z});
        const double Heading = Acres::YawToCore(GetActorRotation().Yaw); // wheel steer added by the wheel component
        const Acres::FPoint2 Read = Acres::RutReadPoint(P.X, P.Y, Heading, Acres::WheelFootprint(Last.Prepared[I], 0.0));
        Acres::UpdateGroundUnderWheel(Ground, P.X, P.Y, Read.X, Read.Y, Config.MaxSinkageM(), SoilInputs[I], WheelGround[I]);
        In.Ground[I] = &WheelGround[I].Sample;
        // In.Motion[I] comes from the engine's suspension trace (compression, rate, contact velocity), converted
        // with ToCore.
    }
    Acres::StepWheels(Config.Vehicle, Wheels, In, Last);
    // Last.Forces[i] go to the engine with ForceToEngine at the bottom of the rut; the rut footprint goes to the farm
    // (Farm->Wheel) or OwnRuts, as the headless host does (Tools/Terramechanics/DriveHost.cpp).
}
