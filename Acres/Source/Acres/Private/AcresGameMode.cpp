// AcresGameMode.cpp: the minimal game mode (AcresGameMode.h). Every decision is the core's.
#include "AcresGameMode.h"

#include "AcresVehicle.h"
#include "Engine/World.h"
#include "EngineUtils.h"
#include "Misc/Paths.h"

#include <string>
#include <vector>

DEFINE_LOG_CATEGORY_STATIC(LogAcresGameMode, Log, All);

namespace
{
FString GameModeText(const std::string& Text) { return FString(UTF8_TO_TCHAR(Text.c_str())); }
std::string GameModeStd(const FString& Text) { return std::string(TCHAR_TO_UTF8(*Text)); }
FString GameModeContentPath(const FString& Path)
{
    return FPaths::IsRelative(Path) ? FPaths::ProjectContentDir() / Path : Path;
}
} // namespace

AAcresGameMode::AAcresGameMode()
{
    DefaultPawnClass = AAcresVehiclePawn::StaticClass();
    bAsyncPhysicsTickEnabled = true; // the farm's water step on the physics thread (the thread rule)
}

bool AAcresGameMode::BuildFarm()
{
    const Acres::FConfigResult Loaded = Acres::LoadVehicleConfig(GameModeStd(GameModeContentPath(ConfigPath)));
    if (!Loaded.Config)
    {
        UE_LOG(LogAcresGameMode, Error, TEXT("%s"), *GameModeText(Loaded.ErrorText()));
        return false;
    }
    Config = *Loaded.Config;
    std::vector<std::string> Errors;
    if (!Acres::LoadMapFiles(GameModeStd(GameModeContentPath(MapFolder)), Map, Errors))
    {
        for (const std::string& E : Errors)
            UE_LOG(LogAcresGameMode, Error, TEXT("%s"), *GameModeText(E));
        return false;
    }
    // The host's farm: the map's cells, the configuration's fields menu (MakeVehicleFarm).
    OwnedFarm = MakeUnique<Acres::FAcresFarmRuntime>();
    std::string Error;
    if (!Acres::MakeVehicleFarm(Config, Map, Acres::FGroundOptions{}, *OwnedFarm, Error))
    {
        UE_LOG(LogAcresGameMode, Error, TEXT("no farm: %s"), *GameModeText(Error));
        OwnedFarm.Reset();
        return false;
    }
    return true;
}

void AAcresGameMode::StartPlay()
{
    // Before Super::StartPlay, which begins play for the level's actors: each placed pawn gets the farm first.
    if (BuildFarm())
        for (TActorIterator<AAcresVehiclePawn> It(GetWorld()); It; ++It)
            It->SetFarm(OwnedFarm.Get());
    Super::StartPlay();
}

APawn* AAcresGameMode::SpawnDefaultPawnAtTransform_Implementation(AController* NewPlayer,
                                                                  const FTransform& SpawnTransform)
{
    UWorld* World = GetWorld();
    if (!World)
        return nullptr;
    // Deferred: SetFarm before FinishSpawning runs the pawn's BeginPlay.
    AAcresVehiclePawn* Pawn = World->SpawnActorDeferred<AAcresVehiclePawn>(GetDefaultPawnClassForController(NewPlayer),
                                                                           SpawnTransform, nullptr, nullptr);
    if (!Pawn)
        return nullptr;
    Pawn->SetFarm(OwnedFarm.Get());
    Pawn->FinishSpawning(SpawnTransform);
    return Pawn;
}

void AAcresGameMode::AsyncPhysicsTickActor(float DeltaTime, float SimTime)
{
    Super::AsyncPhysicsTickActor(DeltaTime, SimTime);
    if (!OwnedFarm)
        return;
    FarmClockS += DeltaTime;
    if (FarmClockS >= FarmStepS) // the runtime's rule (FAcresVehicleRuntime::Finish): the time since the last step
    {
        OwnedFarm->Advance(FarmClockS, Acres::FFarmWeather{});
        FarmClockS = 0.0;
    }
}
