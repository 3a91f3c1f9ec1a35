// The thread rule (AcresVehicleSnapshot.h): the runtime steps on one thread (the engine's physics thread) and
// publishes a snapshot each step; another thread (the game thread) reads only the snapshots. This file needs the
// core alone, so that acres_tsan_tests (ACRES_TSAN=ON: the core and this file under -fsanitize=thread, run by
// .ci/run) finds a data race between the two; physics_tests runs it too.
#include "AcresVehicleRuntime.h"
#include "FixedGround.h"

#include <atomic>
#include <cmath>
#include <gtest/gtest.h>
#include <thread>

using namespace Acres;

TEST(VehicleSnapshot, StepOnOneThreadReadOnAnother)
{
    const FVehicleConfig Config = DefaultMaxxumConfig();
    Acres::Tests::FFixedGround Ground = Acres::Tests::HardGround();
    FAcresVehicleRuntime Runtime(Config, Ground);
    FVehicleSnapshotChannel Channel;
    Runtime.AttachSnapshot(&Channel);
    constexpr int Steps = 600; // 5 s at 1/120 s
    std::atomic<bool> bDone{false};
    std::thread Physics([&] {
        FVehicleBodyState Body;
        Body.XM = 10.0, Body.YM = -4.0, Body.ZM = Config.Vehicle.CgHeightM;
        Body.VelocityMS = {2.0, 0.0, 0.0};
        FVehicleStepCommand Command;
        Command.Controls.Throttle = 0.5;
        for (int I = 0; I < Steps; ++I)
        {
            Body.XM += 2.0 * Command.DtS; // the body moves on: the contact points change each step
            Runtime.StepVehicle(Body, Command);
        }
        bDone = true;
    });
    // The game thread: each snapshot whole (its time is its step count times the step, its points where the body
    // was in that step) and never older than the one before.
    uint64_t Seen = 0, Reads = 0;
    FVehicleSnapshot S;
    while (!bDone || Seen < Steps)
    {
        if (!Channel.ReadIfNewer(Seen, S))
        {
            std::this_thread::yield();
            continue;
        }
        ++Reads;
        EXPECT_GT(S.Step, Seen);
        EXPECT_NEAR(S.TimeS, static_cast<double>(S.Step) * DefaultStepS, 1e-9);
        const double BodyXM = 10.0 + 2.0 * DefaultStepS * static_cast<double>(S.Step);
        // The front contacts lie ahead of the CG by about the CG's distance behind the front axle.
        EXPECT_NEAR(S.ContactPoints[FL].X - BodyXM, Config.Vehicle.WheelForwardOfCgM(FL), 0.05);
        EXPECT_EQ(S.LogRows[RR].Wheel, RR);
        EXPECT_NEAR(S.LogRows[FL].TimeS, S.TimeS, 1e-12);
        EXPECT_FALSE(S.DebugLines[FL].empty());
        Seen = S.Step;
    }
    Physics.join();
    EXPECT_EQ(Seen, static_cast<uint64_t>(Steps));
    EXPECT_GE(Reads, 1u);
    EXPECT_EQ(Channel.Read().Step, static_cast<uint64_t>(Steps));
}

TEST(VehicleSnapshot, NoChannelNoSnapshot)
{
    const FVehicleConfig Config = DefaultMaxxumConfig();
    Acres::Tests::FFixedGround Ground = Acres::Tests::HardGround();
    FAcresVehicleRuntime Runtime(Config, Ground);
    FVehicleSnapshotChannel Channel;
    FVehicleBodyState Body;
    Body.ZM = Config.Vehicle.CgHeightM;
    Runtime.StepVehicle(Body, {});
    EXPECT_EQ(Channel.Read().Step, 0u); // nothing attached: nothing published
    Runtime.AttachSnapshot(&Channel);
    Runtime.StepVehicle(Body, {});
    const FVehicleSnapshot S = Channel.Read();
    EXPECT_EQ(S.Step, 2u);
    EXPECT_NEAR(S.TimeS, 2.0 * DefaultStepS, 1e-12);
    for (int I = 0; I < WheelCount; ++I)
    {
        EXPECT_EQ(S.ContactPoints[I].X, Runtime.ContactPoint(I).X);
        EXPECT_EQ(S.ContactPoints[I].Y, Runtime.ContactPoint(I).Y);
        EXPECT_EQ(S.DebugLines[I], Runtime.DebugLine(I));
        EXPECT_EQ(S.LogRows[I].LoadN, Runtime.StepOutput().Prepared[I].LoadN);
    }
}
