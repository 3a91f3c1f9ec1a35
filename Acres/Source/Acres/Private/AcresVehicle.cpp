// AcresVehicle.cpp: the pawn. The only file of the game that converts between the engine and the core
// (AcresEngineBoundary.h); every physics value comes from the core's vehicle runtime (AcresVehicleRuntime.h).
#include "AcresVehicle.h"

#include "AcresEngineAdapter.h"
#include "AcresEngineBoundary.h"
#include "Components/InputComponent.h"
#include "Components/StaticMeshComponent.h"
#include "Engine/Engine.h"
#include "Engine/World.h"
#include "Misc/CommandLine.h"
#include "Misc/Parse.h"
#include "Misc/Paths.h"
#include "Misc/ScopeLock.h"
#include "PhysicsEngine/BodyInstance.h"
#include "PhysicsProxy/SingleParticlePhysicsProxy.h"

#include <utility>
#include <vector>

DEFINE_LOG_CATEGORY_STATIC(LogAcresVehicle, Log, All);

namespace
{
FString ToFString(const std::string& Text) { return FString(UTF8_TO_TCHAR(Text.c_str())); }
std::string ToStd(const FString& Text) { return std::string(TCHAR_TO_UTF8(*Text)); }
Acres::FCoreVector CoreOf(const FVector& Cm) { return Acres::ToCore({Cm.X, Cm.Y, Cm.Z}); }
FVector EngineOf(const Acres::FEngineVector& V) { return FVector(V.X, V.Y, V.Z); }

/// The Chaos body on the physics thread: the adapter's engine calls (AcresEngineAdapter.h), each a conversion of
/// AcresEngineBoundary.h and one Chaos call. Every decision is the core's StepEngineVehicle.
class FChaosEngineBody final : public Acres::IAcresEngineBody
{
public:
    explicit FChaosEngineBody(Chaos::FRigidBodyHandle_Internal& InRigid) : Rigid(InRigid) {}
    Acres::FEngineBodyPose ReadPose() const override
    {
        // Centre of mass [cm], rotation, velocity [cm/s], angular velocity [rad/s], into core units.
        const FQuat Rotation(Rigid.R());
        const FRotator Angles = Rotation.Rotator();
        const FVector Spin(Rigid.W());
        Acres::FEngineBodyPose P;
        P.CentreOfMassM = CoreOf(FVector(Rigid.X()) + Rotation.RotateVector(FVector(Rigid.CenterOfMass())));
        P.YawRad = Acres::YawToCore(Angles.Yaw);
        P.PitchRad = Acres::PitchToCore(Angles.Pitch);
        P.RollRad = Acres::RollToCore(Angles.Roll);
        P.VelocityMS = CoreOf(FVector(Rigid.V()));
        P.AngularVelocityRadS = Acres::AngularVelocityToCore(Spin.X, Spin.Y, Spin.Z);
        return P;
    }
    void AddForceAtCentreOfMass(const Acres::FCoreVector& ForceN) override
    {
        Rigid.AddForce(EngineOf(Acres::ForceToEngine(ForceN)));
    }
    void AddTorque(const Acres::FCoreVector& TorqueNm) override
    {
        Rigid.AddTorque(EngineOf(Acres::TorqueToEngine(TorqueNm)));
    }
    void ZeroVelocity() override
    {
        Rigid.SetV(FVector::ZeroVector);
        Rigid.SetW(FVector::ZeroVector);
    }

private:
    Chaos::FRigidBodyHandle_Internal& Rigid;
};
} // namespace

AAcresVehiclePawn::AAcresVehiclePawn()
{
    PrimaryActorTick.bCanEverTick = true;
    bAsyncPhysicsTickEnabled = true; // AsyncPhysicsTickActor at the physics step
    Chassis = CreateDefaultSubobject<UStaticMeshComponent>(TEXT("Chassis"));
    Chassis->SetSimulatePhysics(true);
    RootComponent = Chassis;
}

FString AAcresVehiclePawn::ContentPath(const FString& Path) const
{
    return FPaths::IsRelative(Path) ? FPaths::ProjectContentDir() / Path : Path;
}

void AAcresVehiclePawn::RefuseStart(const std::string& Error)
{
    UE_LOG(LogAcresVehicle, Error, TEXT("%s"), *ToFString(Error));
    if (GEngine) // a new line each time (key -1), shown for a minute
        GEngine->AddOnScreenDebugMessage(static_cast<uint64>(-1), 60.0f, FColor::Red,
                                         ToFString("Acres: the vehicle did not start: " + Error));
}

bool AAcresVehiclePawn::LoadVehicle()
{
    // -VehicleConfig=, -VehicleSoilClass=, -VehicleSurface=, -VehicleSoilTexture= (spec, "Command-Line Options").
    // The loader recognises the vehicle from the file (a polaris.json shares the tractor.json beside it).
    FString Path = ConfigPath;
    FParse::Value(FCommandLine::Get(), TEXT("-VehicleConfig="), Path);
    const Acres::FConfigResult Loaded = Acres::LoadVehicleConfig(ToStd(ContentPath(Path)));
    if (!Loaded.Config)
    {
        RefuseStart(Loaded.ErrorText());
        return false;
    }
    for (const std::string& W : Loaded.Warnings)
        UE_LOG(LogAcresVehicle, Warning, TEXT("%s"), *ToFString(W));
    Config = *Loaded.Config;
    std::vector<std::string> Errors;
    if (!Acres::LoadMapFiles(ToStd(ContentPath(MapFolder)), Map, Errors))
        for (const std::string& E : Errors)
            UE_LOG(LogAcresVehicle, Error, TEXT("%s"), *ToFString(E));
    else if (const std::vector<std::string> FieldErrors = Acres::CheckFieldSoilsOnMap(Config, Map); !FieldErrors.empty())
    {
        RefuseStart(FieldErrors.front()); // a menu setting for a field the map does not have
        return false;
    }

    // An unknown value of an option is refused (the core decides; the pawn shows it and does not start).
    Acres::FEngineGroundOptions Given;
    FString Value;
    if (FParse::Value(FCommandLine::Get(), TEXT("-VehicleSoilClass="), Value))
        Given.SoilClass = ToStd(Value);
    if (FParse::Value(FCommandLine::Get(), TEXT("-VehicleSoilTexture="), Value))
        Given.SoilTexture = ToStd(Value);
    if (FParse::Value(FCommandLine::Get(), TEXT("-VehicleSurface="), Value))
        Given.Surface = ToStd(Value);
    Acres::FRuntimeOptions Options;
    std::string Error;
    if (!Acres::ResolveEngineGroundOptions(Config, Given, Options.Ground, Error))
    {
        RefuseStart(Error);
        return false;
    }
    ShownChoice = Options.Ground.Choice;
    // The farm: the game mode's (it steps the water), or the pawn's own farm of the map with the fields menu, as the
    // headless host builds it (MakeVehicleFarm; the runtime steps its water).
    Acres::FAcresFarmRuntime* Farm = SharedFarm;
    Options.bAdvanceFarm = SharedFarm == nullptr;
    if (!Farm)
    {
        OwnFarm = MakeUnique<Acres::FAcresFarmRuntime>();
        if (Acres::MakeVehicleFarm(Config, Map, Options.Ground, *OwnFarm, Error))
            Farm = OwnFarm.Get();
        else
            UE_LOG(LogAcresVehicle, Warning, TEXT("no farm (%s): the vehicle keeps its own ruts"), *ToFString(Error));
    }
    Runtime = MakeUnique<Acres::FAcresVehicleRuntime>(Config, Map, Farm, Options);
    Runtime->AttachSnapshot(&Snapshot);
    // The session log: the core's writer, the headless drive's columns.
    if (!SessionLogPath.IsEmpty())
    {
        const FString LogFile = FPaths::IsRelative(SessionLogPath) ? FPaths::ProjectSavedDir() / SessionLogPath
                                                                   : SessionLogPath;
        if (!SessionLog.Open(ToStd(LogFile),
                             {"version: Acres pawn (AAcresVehiclePawn)", "config: " + Config.SourcePath,
                              "command: " + ToStd(FString(FCommandLine::Get()))},
                             false, Error))
            UE_LOG(LogAcresVehicle, Error, TEXT("the session log: %s"), *ToFString(Error));
    }
    return true;
}

void AAcresVehiclePawn::BeginPlay()
{
    Super::BeginPlay();
    if (!LoadVehicle())
    {
        SetActorTickEnabled(false);
        return;
    }
    // The configuration's mass and centre of mass (VehicleMassProperties) before the first physics step. The chassis
    // mesh's origin is the chassis frame's (the front axle's centre at ground level, Docs/Engine.md): the nudge moves
    // the mesh's own centre of mass to the configuration's. The inertia follows on the physics thread.
    const Acres::FVehicleMassProperties Mass = Acres::VehicleMassProperties(Config.Vehicle);
    Chassis->SetMassOverrideInKg(NAME_None, static_cast<float>(Mass.MassKg), true);
    const FVector MeshCentre = Chassis->GetComponentTransform().InverseTransformPosition(Chassis->GetCenterOfMass());
    Chassis->SetCenterOfMass(EngineOf(Acres::ToEngine(Mass.CentreOfMassM)) - MeshCentre);
}

void AAcresVehiclePawn::ResetRuts()
{
    FScopeLock Guard(&Lock);
    if (Runtime)
        Runtime->ResetOwnRuts();
}

Acres::FSurfaceSelection AAcresVehiclePawn::SampleSurface(const FVector& ContactPointCm) const
{
    if (!Runtime)
        return {};
    const Acres::FCoreVector P = CoreOf(ContactPointCm);
    Acres::FSurfaceChoice Choice;
    {
        FScopeLock Guard(&Lock);
        Choice = ShownChoice;
    }
    // The map's surface source: set at construction, never written by the physics step.
    return Acres::SampleSurface(Config, Choice, Runtime->GroundContext().Source, P.X, P.Y);
}

const Acres::FSoilClass* AAcresVehiclePawn::SoilLibraryClassAt(const FVector& ContactPointCm) const
{
    if (!Runtime)
        return nullptr;
    const Acres::FCoreVector P = CoreOf(ContactPointCm);
    // The soil selection (config, options, menu, map, units): set at construction, never written by the physics step.
    return Acres::SoilLibraryClassAt(Runtime->GroundContext().Soil, P.X, P.Y).Class;
}

TOptional<Acres::ESoilTexture> AAcresVehiclePawn::SoilTextureAt(const FVector& ContactPointCm) const
{
    if (!Runtime)
        return TOptional<Acres::ESoilTexture>();
    const Acres::FCoreVector P = CoreOf(ContactPointCm);
    const std::optional<Acres::ESoilTexture> T = Acres::SoilTextureAt(Runtime->GroundContext().Soil, P.X, P.Y);
    return T ? TOptional<Acres::ESoilTexture>(*T) : TOptional<Acres::ESoilTexture>();
}

void AAcresVehiclePawn::SelectSurfaceKey(int32 Key)
{
    FScopeLock Guard(&Lock);
    if (const std::optional<Acres::FSurfaceChoice> Choice = Acres::SurfaceChoiceForKey(Key))
        PendingChoice = ShownChoice = *Choice;
}

void AAcresVehiclePawn::OnThrottle(float Value)
{
    FScopeLock Guard(&Lock);
    Controls.Throttle = FMath::Clamp(static_cast<double>(Value), 0.0, 1.0);
}

void AAcresVehiclePawn::OnBrake(float Value)
{
    FScopeLock Guard(&Lock);
    Controls.Brake = FMath::Clamp(static_cast<double>(Value), 0.0, 1.0);
}

void AAcresVehiclePawn::OnSteer(float Value)
{
    FScopeLock Guard(&Lock);
    SteerInput = FMath::Clamp(static_cast<double>(Value), -1.0, 1.0);
}

void AAcresVehiclePawn::OnGearUp()
{
    FScopeLock Guard(&Lock);
    const int32 Top = static_cast<int32>(Config.Vehicle.Driveline.GearRatios.size()) - 1;
    Controls.Gear = FMath::Min(Controls.Gear + 1, Top); // -1 is neutral
}

void AAcresVehiclePawn::OnGearDown()
{
    FScopeLock Guard(&Lock);
    Controls.Gear = FMath::Max(Controls.Gear - 1, -1);
}

void AAcresVehiclePawn::SetupPlayerInputComponent(UInputComponent* Input)
{
    Super::SetupPlayerInputComponent(Input);
    // Keys 0 (the mapped surface) to 6 (templates 0 .. 5), as the spec's key table.
    Input->BindKey(EKeys::Zero, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<0>);
    Input->BindKey(EKeys::One, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<1>);
    Input->BindKey(EKeys::Two, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<2>);
    Input->BindKey(EKeys::Three, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<3>);
    Input->BindKey(EKeys::Four, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<4>);
    Input->BindKey(EKeys::Five, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<5>);
    Input->BindKey(EKeys::Six, IE_Pressed, this, &AAcresVehiclePawn::OnSurfaceKey<6>);
    // The driver: axis mappings of the project's input settings (Docs/Engine.md), gears on E and Q.
    Input->BindAxis(TEXT("AcresThrottle"), this, &AAcresVehiclePawn::OnThrottle);
    Input->BindAxis(TEXT("AcresBrake"), this, &AAcresVehiclePawn::OnBrake);
    Input->BindAxis(TEXT("AcresSteer"), this, &AAcresVehiclePawn::OnSteer);
    Input->BindKey(EKeys::E, IE_Pressed, this, &AAcresVehiclePawn::OnGearUp);
    Input->BindKey(EKeys::Q, IE_Pressed, this, &AAcresVehiclePawn::OnGearDown);
}

void AAcresVehiclePawn::TraceGround()
{
    // Down from 2 m above each wheel's contact (the last snapshot's) to 5 m below: the engine's ground height there
    // (the landscape, or a road mesh). One frame old when the physics step reads it.
    UWorld* World = GetWorld();
    if (!World || !Runtime)
        return;
    FCollisionQueryParams Params(TEXT("AcresGround"), false, this);
    std::array<double, Acres::WheelCount> Heights{};
    const double TopZM = Acres::ToCore({0.0, 0.0, GetActorLocation().Z}).Z + 2.0;
    for (int32 I = 0; I < Acres::WheelCount; ++I)
    {
        const Acres::FPoint2 P = Shown.ContactPoints[I];
        const FVector Top = EngineOf(Acres::ToEngine({P.X, P.Y, TopZM}));
        const FVector Bottom = EngineOf(Acres::ToEngine({P.X, P.Y, TopZM - 7.0}));
        FHitResult Hit;
        Heights[I] = World->LineTraceSingleByChannel(Hit, Top, Bottom, ECC_WorldStatic, Params)
                         ? CoreOf(Hit.ImpactPoint).Z
                         : TopZM - 7.0;
    }
    FScopeLock Guard(&Lock);
    GroundZM = Heights;
}

void AAcresVehiclePawn::WriteSessionLog()
{
    if (!SessionLog.IsOpen() || Shown.Step == 0 || Shown.TimeS < NextLogS - 1e-9)
        return;
    NextLogS = Shown.TimeS + 1.0 / FMath::Max(static_cast<double>(SessionLogHz), 1e-3);
    if (!SessionLog.Write(Shown.LogRows))
        UE_LOG(LogAcresVehicle, Error, TEXT("the session log stopped: %s"), *ToFString(SessionLog.Error()));
}

void AAcresVehiclePawn::Tick(float DeltaSeconds)
{
    Super::Tick(DeltaSeconds);
    // The game thread reads only the snapshot the physics step published (never Runtime's step results).
    Acres::FVehicleSnapshot Newer;
    if (Snapshot.ReadIfNewer(Shown.Step, Newer))
    {
        Shown = std::move(Newer);
        WriteSessionLog();
    }
    TraceGround();
    if (!bShowWheelDebug || !GEngine)
        return;
    for (int32 I = 0; I < Acres::WheelCount; ++I)
        GEngine->AddOnScreenDebugMessage(static_cast<uint64>(GetUniqueID()) * 8 + I, 0.0f, FColor::White,
                                         ToFString(Shown.DebugLines[I]));
}

void AAcresVehiclePawn::AsyncPhysicsTickActor(float DeltaTime, float SimTime)
{
    Super::AsyncPhysicsTickActor(DeltaTime, SimTime);
    FBodyInstance* Body = Chassis ? Chassis->GetBodyInstance() : nullptr;
    FPhysicsActorHandle Handle = Body ? Body->GetPhysicsActorHandle() : nullptr;
    Chaos::FRigidBodyHandle_Internal* Rigid = Handle ? Handle->GetPhysicsThreadAPI() : nullptr;
    if (!Runtime || !Rigid)
        return;
    FScopeLock Guard(&Lock);
    if (PendingChoice)
    {
        Runtime->SetSurfaceChoice(*PendingChoice);
        PendingChoice.Reset();
    }
    if (!bInertiaSet)
    {
        // The principal inertia of the configuration [kg cm^2] (the chassis axes are the mesh's principal axes).
        const Acres::FVehicleMassProperties Mass = Acres::VehicleMassProperties(Config.Vehicle);
        const Acres::FEngineVector I = Acres::InertiaToEngine(
            {Mass.RollInertiaKgM2, Mass.PitchInertiaKgM2, Mass.YawInertiaKgM2});
        const Acres::FEngineVector InvI = Acres::InverseInertia(I);
        Rigid->SetI(Chaos::FVec3f(static_cast<float>(I.X), static_cast<float>(I.Y), static_cast<float>(I.Z)));
        Rigid->SetInvI(Chaos::FVec3f(static_cast<float>(InvI.X), static_cast<float>(InvI.Y), static_cast<float>(InvI.Z)));
        bInertiaSet = true;
    }
    Acres::FVehicleStepCommand Command;
    Command.Controls = Controls;
    Command.SteerRad = FMath::DegreesToRadians(MaxSteerAngleDeg) * SteerInput;
    Command.DtS = DeltaTime;
    // The core: the body state, ground, wheels, standstill hold, each force at the centre of mass with its moment
    // (P - C) x F, ruts, the farm's water, the at-rest rule (AcresEngineAdapter.h).
    FChaosEngineBody Engine(*Rigid);
    Acres::StepEngineVehicle(*Runtime, Engine, GroundZM, Command); // publishes the snapshot the game thread reads
}
