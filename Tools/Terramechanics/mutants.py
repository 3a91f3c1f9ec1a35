#!/usr/bin/env python3
"""mutants.py: hand-made mutation testing of the laws (issue 25; Docs/Testing.md, "Mutation testing").

Each mutation is a small plausible change to a law of the core (a constant, an exponent, a sign, a floor, a check):
(file, old text, new text, what it breaks). For each one the script
  1. replaces the old text (it must occur exactly once) in the file,
  2. rebuilds physics_tests incrementally,
  3. runs the suite without the golden state hashes (Determinism.GoldenStateHashes*), and then the goldens alone,
  4. restores the file (always: try/finally, also on Ctrl-C),
and reports whether a test other than the goldens caught it, and which.

It refuses to run on a tree with uncommitted changes (the restore puts back the committed text) and rebuilds the
unmutated physics_tests at the end. A tool to run before a change lands, not a CI step (CI runs only --check:
every old text still occurs once): the first 40 mutants took 25 minutes on 2 shared cores with --fail-fast,
mutants 49-86 5 to 16 s each (Docs/Testing.md has the filter and the tables of each run). Usage, from the
repository root after the build:

    nice python3 Tools/Terramechanics/mutants.py [--build build] [--only 1,5,9] [--filter GTEST_FILTER]
                                                 [--report out/mutants.md] [--fail-fast] [--list] [--check]
"""
import argparse
import os
import re
import signal
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CORE = "Acres/Source/AcresCore/Private/"
GOLDENS = "Determinism.GoldenStateHashes*"

# (file, old, new, what it breaks). Only .cpp files: a header would rebuild every test file.
MUTANTS = [
    # Issue 25's first list: not caught before.
    (CORE + "AcresVehicleModelInternal.h", "std::exp(-DtS * std::max(SlipSpeedFloorMS, std::abs(VxMS)) / RelaxationLengthM)",
     "std::exp(-DtS * std::abs(VxMS) / RelaxationLengthM)", "lateral relaxation: speed floor dropped"),
    (CORE + "AcresSoilModel.cpp", "return SaturatedConductivityMS * std::sqrt(S) * Inner * Inner;",
     "return SaturatedConductivityMS * S * Inner * Inner;", "Mualem: sqrt(S_e) -> S_e"),
    (CORE + "AcresFarmRuntime.cpp", "if (K > 0 && Key <= LastKey)", "if (false && K > 0 && Key <= LastKey)",
     "save loader: chunk-order refusal removed"),
    (CORE + "AcresContactLaws.cpp", "BekkerCompactionWorkN(B, C.BekkerKPaM, S.BekkerN, C.SinkageM, RutDepthM) / N",
     "BekkerCompactionWorkN(B, C.BekkerKPaM, S.BekkerN, C.SinkageM, 0.5 * RutDepthM) / N",
     "legacy rut share: half the rut counted"),
    (CORE + "AcresFarmRuntime.cpp", "(1.0 - 0.8 * Compacted)", "(1.0 - 0.5 * Compacted)",
     "infiltration: compaction factor 0.8 -> 0.5"),
    (CORE + "AcresSettling.cpp", "if (std::abs(Share) > Wheels[I].LimitN)", "if (false)",
     "standstill hold: slide check removed"),
    (CORE + "AcresVehicleRuntime.cpp", "return FCoreVector{X2, Y1 * Cr + Z2 * Sr, -Y1 * Sr + Z2 * Cr};",
     "return FCoreVector{X2, Y1 * Cr - Z2 * Sr, Y1 * Sr + Z2 * Cr};", "BodyStateFromWorld: roll sign"),
    # Caught only by the golden hashes before.
    (CORE + "AcresContactLaws.cpp", "ResistanceN * SaturatingTanh(VxMS / 0.1)", "ResistanceN * SaturatingTanh(VxMS / 0.05)",
     "R_eff smoothing 0.1 -> 0.05 m/s"),
    (CORE + "AcresContactLaws.cpp", "std::max(0.1, ContactLengthM) / std::max(0.3, std::abs(VxMS))",
     "std::max(0.1, ContactLengthM) / std::max(0.1, std::abs(VxMS))", "slip lag: speed floor 0.3 -> 0.1 m/s"),
    # Soil state and its published laws.
    (CORE + "AcresSoilModel.cpp", "return std::pow(1.0 + std::pow(AlphaPerM * std::max(0.0, SuctionPa) / WaterUnitWeightNM3, N), -M);",
     "return std::pow(1.0 + std::pow(std::max(0.0, SuctionPa) / AlphaPerM / WaterUnitWeightNM3, N), -M);",
     "van Genuchten: alpha inverted"),
    (CORE + "AcresSoilModel.cpp", "return std::min(SuctionStressLimitPa, Se * SuctionPa);",
     "return std::min(SuctionStressLimitPa, Se * Se * SuctionPa);", "Lu-Likos: S_e psi -> S_e^2 psi"),
    (CORE + "AcresSoilModel.cpp", "StructureFactor * 170e3 * std::pow(100.0,", "StructureFactor * 150e3 * std::pow(100.0,",
     "Wroth-Wood: 170 kPa -> 150 kPa"),
    (CORE + "AcresSoilModel.cpp", "F.Ngamma = 2.0 * (F.Nq + 1.0) * T;", "F.Ngamma = 1.5 * (F.Nq - 1.0) * T;",
     "Vesic N_gamma -> Hansen's"),
    (CORE + "AcresSoilModel.cpp", "std::min(Class.ThetaSaturated, 0.95 * (1.0 - DensityKgM3 / ParticleDensityKgM3))",
     "std::min(Class.ThetaSaturated, 0.90 * (1.0 - DensityKgM3 / ParticleDensityKgM3))", "theta_s(rho): 0.95 -> 0.90"),
    (CORE + "AcresSoilModel.cpp", "return std::clamp(DensityKgM3, 0.7 * Class.LooseDensityKgM3, Class.MaxDensityKgM3);",
     "return std::clamp(DensityKgM3, 0.6 * Class.LooseDensityKgM3, Class.MaxDensityKgM3);", "density clamp 0.7 -> 0.6 rho_l"),
    (CORE + "AcresSoilModel.cpp", "S.PhiDeg = std::clamp(Pl + (Pf - Pl) * S.P, Pl - 3.0, Pf + 4.0);",
     "S.PhiDeg = std::clamp(Pl + (Pf - Pl) * S.P, Pl - 3.0, Pf + 2.0);", "friction clamp phi_f + 4 -> + 2 deg"),
    (CORE + "AcresSoilModel.cpp", "Smoothstep((S.Se - 0.9) / 0.1) * WaterUnitWeightNM3", "Smoothstep((S.Se - 0.8) / 0.2) * WaterUnitWeightNM3",
     "buoyant unit weight from S_e 0.9 -> 0.8"),
    (CORE + "AcresSoilModel.cpp", "const double WetShare = std::max(Wetness, Smoothstep((S.Se - 0.7) / 0.3));",
     "const double WetShare = Wetness;", "rubber friction: layer wetting dropped"),
    (CORE + "AcresSoilModel.cpp", "const double DW = (S.W - WPeak) / 0.06;", "const double DW = (S.W - WPeak) / 0.08;",
     "metal adhesion width 0.06 -> 0.08"),
    (CORE + "AcresSoilModel.cpp", "Rho0 * CompactionLayerM / (CompactionLayerM - 0.5 * Rut)",
     "Rho0 * CompactionLayerM / (CompactionLayerM - Rut)", "compacted density: 0.5 z_rut -> z_rut"),
    # Tyre on soil.
    (CORE + "AcresSoilModel.cpp", "const double Base = 3.0 * LoadN / ((3.0 - N) * (Kc + WidthM * Kphi) * std::sqrt(2.0 * RadiusM));",
     "const double Base = 3.0 * LoadN / ((3.0 - N) * (Kc / WidthM + Kphi) * std::sqrt(2.0 * RadiusM));",
     "Bekker rigid sinkage: (k_c + b k_phi) -> (k_c / b + k_phi)"),
    (CORE + "AcresSoilModel.cpp", "return WidthM * BekkerKPaM * (std::pow(SinkageM, N + 1.0) - std::pow(Zr, N + 1.0)) / (N + 1.0);",
     "return WidthM * BekkerKPaM * (std::pow(SinkageM, N + 1.0) - std::pow(Zr, N + 1.0)) / N;",
     "compaction work: / (n + 1) -> / n"),
    (CORE + "AcresSoilModel.cpp", "(0.67 * (2.0 / 3.0) * Soil.CohesionPa * Zf * Kpc", "(0.67 * Soil.CohesionPa * Zf * Kpc",
     "bulldozing: 2/3 c dropped"),
    (CORE + "AcresSoilModel.cpp", "(TauP - Tau0) * (1.0 + 0.64 * Lam * (Pi / 2.0 - std::atan(Lam)))",
     "(TauP - Tau0) * (1.0 + 0.32 * Lam * (Pi / 2.0 - std::atan(Lam)))", "grouser capacity: 0.64 -> 0.32"),
    (CORE + "AcresSoilModel.cpp", "return Soil.RubberAdhesionPa * ContactAreaM2 + Soil.RubberFriction * LoadN;",
     "return 0.5 * Soil.RubberAdhesionPa * ContactAreaM2 + Soil.RubberFriction * LoadN;",
     "interface capacity: adhesion halved"),
    (CORE + "AcresSoilModel.cpp", "D.RollingCoefficient = Tyre.Hysteresis * D.DeflectionM / std::max(0.05, B * Tyre.AspectRatio);",
     "D.RollingCoefficient = Tyre.Hysteresis * D.DeflectionM / std::max(0.05, B);", "hard rolling: aspect ratio dropped"),
    (CORE + "AcresVehicleModelInternal.h", "const double E = std::exp(-std::abs(SlipT) * ContactLengthM / (2.0 * ShearModulusM));",
     "const double E = std::exp(-std::abs(SlipT) * ContactLengthM / ShearModulusM);", "Janosi: l / (2 K) -> l / K"),
    (CORE + "AcresVehicleModelInternal.h", "const double Hr = std::max(0.05, RelaxationLengthM);\n    const double Rate",
     "const double Hr = std::max(0.02, RelaxationLengthM);\n    const double Rate", "shear displacement: h_r floor 0.05 -> 0.02"),
    # Hard surfaces, lateral, water.
    (CORE + "AcresSoilModel.cpp", "return DryFriction * (1.0 - std::clamp(Wetness, 0.0, 1.0) * (1.0 - WetToDryRatio));",
     "return DryFriction * (1.0 - std::clamp(Wetness, 0.0, 1.0) * WetToDryRatio);", "hard friction: wet ratio inverted"),
    (CORE + "AcresSoilModel.cpp", "double LegacyHardWetFactor(double Wetness) { return 1.0 - 0.35 * std::clamp(Wetness, 0.0, 1.0); }",
     "double LegacyHardWetFactor(double Wetness) { return 1.0 - 0.25 * std::clamp(Wetness, 0.0, 1.0); }",
     "legacy wet factor 0.35 -> 0.25"),
    (CORE + "AcresVehicleModelInternal.h", "return std::sqrt(std::max(0.0, GripForceN * GripForceN - LateralForceN * LateralForceN));",
     "return std::max(0.0, GripForceN - std::abs(LateralForceN));", "friction circle -> friction diamond"),
    (CORE + "AcresVehicleModelInternal.h", "const double Scale = -0.5 * WaterDensityKgM3 * DragCd * Aw * Speed;",
     "const double Scale = -WaterDensityKgM3 * DragCd * Aw * Speed;", "water drag: 1/2 dropped"),
    (CORE + "AcresSimModel.cpp", "return std::atan2(VyMS, std::max(SlipSpeedFloorMS, std::abs(VxMS)));",
     "return std::atan2(VyMS, std::abs(VxMS) + 1e-9);", "slip angle: speed floor dropped"),
    # Ruts, soil water, the farm.
    (CORE + "AcresFarmRuntime.cpp", "S.Wetness = std::min(1.0, std::max({S.LayerWetting, S.RainFilm, S.WaterDepthM / FullWetnessWaterM}));",
     "S.Wetness = std::min(1.0, std::max(S.LayerWetting, S.WaterDepthM / FullWetnessWaterM));", "wetness: rain film dropped"),
    (CORE + "AcresFarmRuntime.cpp", "const double Capacity = Cls->ConductivityMS * (1.0 + 2.0 * (1.0 - Se))",
     "const double Capacity = Cls->ConductivityMS * (1.0 + 1.0 * (1.0 - Se))", "infiltration: dry boost 2 -> 1"),
    (CORE + "AcresFarmRuntime.cpp", "PondM = std::max(0.0, PondM - HardRunoffMS * Dt);", "PondM = std::max(0.0, PondM);",
     "hard surfaces keep their water"),
    (CORE + "AcresRutMap.cpp", "return static_cast<uint16_t>(std::clamp(DepthM, 0.0, MaxRutDepthM) / FRutMap::DepthUnitM + 0.5);",
     "return static_cast<uint16_t>(std::clamp(DepthM, 0.0, MaxRutDepthM) / FRutMap::DepthUnitM);",
     "rut depth quantised by truncation, not rounding"),
    # Drivelines and the engine boundary.
    (CORE + "AcresDriveline.cpp", "return FValueSlope{Dir * P.Efficiency * G * E.Value, P.Efficiency * G * G * E.Slope};",
     "return FValueSlope{Dir * G * E.Value, G * G * E.Slope};", "powershift: driveline efficiency dropped"),
    (CORE + "AcresDriveline.cpp", "Brake[I] = 1.5 * Bk * Wheels[I].LoadN * Wheels[I].RadiusM;",
     "Brake[I] = 1.0 * Bk * Wheels[I].LoadN * Wheels[I].RadiusM;", "brakes 1.5 b_k N r -> 1.0"),
    (CORE + "AcresEngineBoundary.cpp", "double RollToCore(double EngineRollDeg) { return DegToRad(EngineRollDeg); }",
     "double RollToCore(double EngineRollDeg) { return -DegToRad(EngineRollDeg); }", "engine boundary: roll sign"),
    # Issue 25, one law in one place (Docs/Testing.md, "Mutation testing": the second run).
    (CORE + "AcresContactLaws.cpp", "BekkerCompactionWorkN(B, C.BekkerKPaM, S.BekkerN, C.SinkageM, RutDepthM) / N",
     "BekkerCompactionWorkN(B, C.BekkerKPaM, S.BekkerN + 0.1, C.SinkageM, RutDepthM) / N",
     "legacy compaction work: exponent n + 1 -> n + 1.1"),
    (CORE + "AcresSoilModel.cpp", "        return std::nullopt;\n    return Index;\n}",
     "        return std::nullopt;\n    return Index > 0 ? Index - 1 : Index;\n}", "soil class index: off by one"),
    (CORE + "AcresSoilModel.cpp", "        return Q[*Index];", "        return Q[*Index % 3];",
     "reference bearing: the cache read at another class's row"),
    (CORE + "AcresSurfaceMap.cpp", "    return SoilLibraryClassAt(Ctx, X, Y).Texture;",
     "    return Ctx.OptionTexture ? Ctx.OptionTexture : SoilLibraryClassAt(Ctx, X, Y).Texture;",
     "SoilTextureAt: the option read before the class's rule (the old disagreement)"),
    (CORE + "AcresRutMap.cpp", "const uint16_t New = Quantize(RutAfterPass(Current, WheelDepthM));",
     "const uint16_t New = Quantize(Current + RutOfOnePass(WheelDepthM));",
     "rut rule: each pass adds to the rut (the invariant broken)"),
    (CORE + "AcresRutMap.cpp", "const uint16_t Target = Quantize(DeepestRutM(WheelDepthM));",
     "const uint16_t Target = Quantize(DeepestRutM(0.9 * WheelDepthM));", "footprint press: target of 0.9 z_w"),
    (CORE + "AcresFarmRuntime.cpp", "if (D * FRutMap::DepthUnitM > RutLimitM + FRutMap::DepthUnitM)",
     "if (D * FRutMap::DepthUnitM > 2.0 * RutLimitM + FRutMap::DepthUnitM)", "save loader: twice the deepest rut allowed"),
    (CORE + "AcresVehicleRuntime.cpp", "L.MaxRutDepthM = std::max(DeepestRutM(std::max(Config.Vehicle.MaxSinkageM, Config.Soil.MaxSinkageM)), 1e-3);",
     "L.MaxRutDepthM = std::max(DeepestRutM(Config.Soil.MaxSinkageM), 1e-3);", "layout rut bound: the vehicle's limit dropped"),
    # Issue 25, a test per law (Docs/Testing.md, "Every law and its direct test"): one mutant for each law that got a
    # new direct test (Smoothstep and SuspensionLoad live in public headers and are left out: see the rule above).
    (CORE + "AcresSoilModel.cpp", "{ return Kc / WidthM + Kphi; }", "{ return Kc * WidthM + Kphi; }",
     "Bekker modulus: k_c / b -> k_c b"),
    (CORE + "AcresSoilModel.cpp", "return BekkerKPaM * std::pow(SinkageM, N); }",
     "return BekkerKPaM * std::pow(SinkageM, N + 0.1); }", "Bekker pressure: z^n -> z^(n + 0.1)"),
    (CORE + "AcresSoilModel.cpp", "return std::pow(GroundPressurePa / BekkerKPaM, 1.0 / N);",
     "return std::pow(GroundPressurePa / BekkerKPaM, 1.0 / (N + 0.1));", "flexible sinkage: 1 / n -> 1 / (n + 0.1)"),
    (CORE + "AcresSoilModel.cpp", "std::sqrt(2.0 * RadiusM) / 3.0;", "std::sqrt(RadiusM) / 3.0;",
     "flexible threshold load: sqrt(2 r) -> sqrt(r)"),
    (CORE + "AcresSoilModel.cpp", "std::min(LoadN / (WidthM * GroundPressurePa), 1.6 * RadiusM)",
     "std::min(LoadN / (WidthM * GroundPressurePa), 1.8 * RadiusM)", "flat length limit 1.6 r -> 1.8 r"),
    (CORE + "AcresSoilModel.cpp", "RadiusM * RadiusM - FlatLengthM * FlatLengthM / 4.0",
     "RadiusM * RadiusM - FlatLengthM * FlatLengthM / 2.0", "flexible deflection: l_f^2 / 4 -> l_f^2 / 2"),
    (CORE + "AcresSoilModel.cpp", "const double Arc = H > 0.0 ? std::sqrt(R * R - H * H) : R;",
     "const double Arc = H > 0.0 ? std::sqrt(R * R - H * H) : 0.5 * R;", "contact: buried front arc r -> r / 2"),
    (CORE + "AcresSoilModel.cpp", "* std::sqrt(SlipSinkageM / Zs)", "* (SlipSinkageM / Zs)",
     "compaction resistance: entry factor sqrt(z_j / z_s) -> z_j / z_s"),
    (CORE + "AcresSoilModel.cpp", "const double Zf = std::max(0.0, SlipSinkageM - RutDepthM);",
     "const double Zf = std::max(0.0, SlipSinkageM - 0.5 * RutDepthM);", "bulldozing: half the rut counted"),
    (CORE + "AcresSoilModel.cpp", "PressurePa / (Tyre.LugAreaRatio * BekkerKPaM)", "PressurePa / BekkerKPaM",
     "lug embedding: lug area ratio dropped"),
    (CORE + "AcresSoilModel.cpp", "Tau0 * (1.0 + 2.0 * Lam)", "Tau0 * (1.0 + Lam)",
     "grouser capacity: cohesive factor 1 + 2 lambda -> 1 + lambda"),
    (CORE + "AcresSoilModel.cpp", "return 1.0 - (1.0 - LugAreaRatio) * Embedding * (1.0 - UndrainedShare);",
     "return 1.0 - (1.0 - LugAreaRatio) * Embedding * (1.0 - 0.5 * UndrainedShare);", "interface share: f_u halved"),
    (CORE + "AcresSoilModel.cpp", "return SoilCapacityN - Share * std::max(0.0, SoilCapacityN - InterfaceCapacity);",
     "return SoilCapacityN - Share * std::abs(SoilCapacityN - InterfaceCapacity);",
     "shear capacity: max(0, H_soil - H_int) -> abs(H_soil - H_int)"),
    (CORE + "AcresSoilModel.cpp", "if (Tyre.InflationPa > 0.0 && Pg < Z.RigidPressurePa)",
     "if (Pg < Z.RigidPressurePa)", "tyre sinkage: inflation 0 no longer rigid"),
    (CORE + "AcresSoilModel.cpp", "std::min(TauD, TauU)", "std::max(TauD, TauU)",
     "shear strength: more water may increase it (min -> max)"),
    (CORE + "AcresSoilModel.cpp", "return Class.ThetaResidual + Se * (SaturatedThetaAtDensity(Class, Rho) - Class.ThetaResidual);",
     "return Se * SaturatedThetaAtDensity(Class, Rho);", "theta at S_e: theta_r dropped"),
    (CORE + "AcresSoilModel.cpp", "std::pow(Moisture, Class.ConeShapeExponent)", "Moisture",
     "cone index: shape exponent q dropped"),
    (CORE + "AcresSurfaceMap.cpp", '{ESurfaceClass::Concrete, "concrete", 55, "concrete"}',
     '{ESurfaceClass::Concrete, "concrete", 50, "concrete"}', "surface priority: concrete 55 -> 50"),
    (CORE + "AcresWheelLoad.cpp", "P.RollingCoefficient = Ground.Rolling;", "P.RollingCoefficient = 0.01;",
     "PrepareWheel: hard rolling coefficient of the template dropped"),
    (CORE + "AcresWheelLoad.cpp", "return PrepareWheel(Wheel, Ground, Motion, State, DtS);",
     "FWheelState Copy = State;\n    return PrepareWheel(Wheel, Ground, Motion, Copy, DtS);",
     "PrepareUtvWheel: the wheel state not written back"),
    (CORE + "AcresDriveline.cpp", "const double Target = AxleTorqueNm - Side * B;",
     "const double Target = AxleTorqueNm - 0.5 * Side * B;", "wheel speed: half the brake torque"),
    (CORE + "AcresDriveline.cpp", "return {F.Value, F.Slope * St.Slope};", "return {F.Value, F.Slope};",
     "shear force slope: chain rule ds_t/dw dropped"),
    (CORE + "AcresVehicleModelInternal.h", "F = {std::clamp(F.Value, -Limit, Limit), 0.0};",
     "F = {std::clamp(F.Value, -Limit, Limit), F.Slope};", "tyre force slope: not 0 under the friction circle"),
    (CORE + "AcresDriveline.cpp", "BR = Pressure * P.RearBrakeGainNmPerPa", "BR = Pressure * P.FrontBrakeGainNmPerPa",
     "CVT brakes: the rear gain is the front's"),
    (CORE + "AcresDriveline.cpp", "const double PowerTorque = P.Efficiency * P.EnginePowerW / std::max(Speed, 1e-6);",
     "const double PowerTorque = P.EnginePowerW / std::max(Speed, 1e-6);", "CVT: driveline efficiency dropped"),
    (CORE + "AcresDriveline.cpp", "const double FadeArg = (TopSpeed - Speed * Radius) / (0.1 * TopSpeed);",
     "const double FadeArg = (TopSpeed - Speed * Radius) / (0.2 * TopSpeed);", "CVT: fade over 10 % -> 20 % of the top speed"),
    (CORE + "AcresSettling.cpp", "F.LongitudinalForceN = F.ShearForceN - F.EffectiveResistanceN;",
     "F.LongitudinalForceN = F.ShearForceN;", "SettleWheels: F_x without R_eff"),
    (CORE + "AcresDriveline.cpp", "const double Share = (Set - Speed) / Droop;",
     "const double Share = (Set - Speed) / (2.0 * Droop);", "powershift governor: droop band doubled"),
    (CORE + "AcresDriveline.cpp", "return {A.TorqueNm + Slope * (Speed - A.SpeedRadS), Slope};",
     "return {B.TorqueNm, Slope};", "engine curve: a step at the next point, not linear"),
    (CORE + "AcresSurfaceMap.cpp", 'const FSurfaceTemplate* Fallback = Config.FindSurface("dry_soil");',
     'const FSurfaceTemplate* Fallback = Config.FindSurface("wet_soil");', "mapped templates: fallback wet_soil"),
    (CORE + "AcresFarmRuntime.cpp", "const double Drain = std::min(MualemK * Dt,", "const double Drain = std::min(0.5 * MualemK * Dt,",
     "drainage at half Mualem's conductivity"),
    (CORE + "AcresFarmRuntime.cpp", "std::clamp((Th - ThetaWp) / std::max(1e-6, ThetaFc - ThetaWp), 0.0, 1.0)",
     "std::clamp((Th - ThetaWp) / std::max(1e-6, ThetaFc), 0.0, 1.0)",
     "evaporation: the factor over theta_fc, not theta_fc - theta_wp"),
    (CORE + "AcresFarmRuntime.cpp", "Film[I] = static_cast<float>(Rain * RainFilmTimeS + (Film[I] - Rain * RainFilmTimeS) * FilmDecay);",
     "Film[I] = static_cast<float>(Rain * 0.5 * RainFilmTimeS + (Film[I] - Rain * RainFilmTimeS) * FilmDecay);",
     "rain film: its steady state halved"),
    (CORE + "AcresSoilModel.cpp", "S.Psi = std::min(SuctionLimitPa, VanGenuchtenSuctionPa(",
     "S.Psi = std::min(2.0 * SuctionLimitPa, VanGenuchtenSuctionPa(", "suction cap 1.5 MPa -> 3 MPa"),
    (CORE + "AcresSoilModel.cpp", "ConeIndexMinPa, ConeIndexMaxPa);", "0.5 * ConeIndexMinPa, ConeIndexMaxPa);",
     "cone index floor 20 kPa -> 10 kPa"),
    (CORE + "AcresSoilModel.cpp", "Pl - 3.0, Pf + 4.0", "Pl - 5.0, Pf + 4.0", "friction clamp phi_l - 3 -> - 5 deg"),
    (CORE + "AcresSoilModel.cpp", "S.CPrimePa = std::max(0.0, Class.LooseCohesionPa", "S.CPrimePa = std::max(-1e9, Class.LooseCohesionPa",
     "drained cohesion: the floor 0 dropped"),
    (CORE + "AcresDriveline.cpp", "return (1.0 + Lead) * Wheels[RL].RadiusM / Wheels[FL].RadiusM;",
     "return (1.0 + 2.0 * Lead) * Wheels[RL].RadiusM / Wheels[FL].RadiusM;", "front drive: twice the lead"),
]


def run(cmd, **kw):
    return subprocess.run(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, **kw)


def failed_tests(output):
    return sorted(set(re.findall(r"^\[  FAILED  \] ([A-Za-z0-9_]+\.[A-Za-z0-9_/]+)", output, re.M)))


def interrupted(Signal, Frame):
    raise KeyboardInterrupt  # SIGTERM as Ctrl-C: the finally blocks restore the file


def main():
    signal.signal(signal.SIGTERM, interrupted)
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--build", default="build", help="the CMake build folder (default build)")
    ap.add_argument("--only", default="", help="mutant numbers (1-based) to run: 1,5,9 or 1-32")
    ap.add_argument("--filter", default="", help="a gtest filter for the suite (default: all but the goldens)")
    ap.add_argument("--report", default="", help="also write the table to this Markdown file")
    ap.add_argument("--fail-fast", action="store_true",
                    help="stop the suite at the first failing test (faster; names the first test that caught it)")
    ap.add_argument("--list", action="store_true", help="list the mutants and exit")
    ap.add_argument("--check", action="store_true",
                    help="check that each mutant's old text occurs exactly once in its file, and exit (CI)")
    ap.add_argument("--timeout", type=float, default=900.0, help="per build or run [s]")
    A = ap.parse_args()

    if A.list:
        for N, (F, _, _, What) in enumerate(MUTANTS, 1):
            print(f"{N:3d}  {F.split('/')[-1]:28s} {What}")
        return 0
    if A.check:  # a refactor that moves a law must move its mutants with it (no build, no run)
        Stale = [(N, F, open(os.path.join(ROOT, F), encoding="utf-8").read().count(Old))
                 for N, (F, Old, _, _) in enumerate(MUTANTS, 1)]
        for N, F, Count in Stale:
            if Count != 1:
                print(f"mutants.py: mutant {N} is stale: its old text occurs {Count} times in {F} (must be 1)",
                      file=sys.stderr)
        Bad = sum(1 for _, _, Count in Stale if Count != 1)
        print(f"mutants.py --check: {len(MUTANTS) - Bad} of {len(MUTANTS)} mutants apply")
        return 1 if Bad else 0
    Dirty = run(["git", "status", "--porcelain", "--untracked-files=no"]).stdout.strip()
    if Dirty:
        print("mutants.py: the tree has uncommitted changes; commit or stash them first (the restore puts back the "
              "committed text):\n" + Dirty, file=sys.stderr)
        return 2
    Chosen = []
    for Part in filter(None, A.only.split(",")):
        Low, _, High = Part.partition("-")
        Chosen += list(range(int(Low), int(High or Low) + 1))
    Chosen = Chosen or list(range(1, len(MUTANTS) + 1))
    Binary = os.path.join(ROOT, A.build, "Tools", "Terramechanics", "physics_tests")
    Filter = A.filter or "-" + GOLDENS
    if Filter.startswith("-"):
        Filter = "*" + Filter  # gtest: a negative pattern alone excludes from all
    Rows = []
    for N in Chosen:
        File, Old, New, What = MUTANTS[N - 1]
        Path = os.path.join(ROOT, File)
        with open(Path, encoding="utf-8") as H:
            Text = H.read()
        if Text.count(Old) != 1:
            Rows.append((N, File, What, "stale", f"old text found {Text.count(Old)} times", "-", 0.0))
            print(f"[{N}] {What}: STALE (old text found {Text.count(Old)} times)", flush=True)
            continue
        Start = time.time()
        try:
            with open(Path, "w", encoding="utf-8") as H:
                H.write(Text.replace(Old, New))
            B = run(["nice", "cmake", "--build", A.build, "--target", "physics_tests"], timeout=A.timeout)
            if B.returncode != 0:
                Verdict, By, Golden = "does not build", "-", "-"
            else:
                R = run([Binary, "--gtest_filter=" + Filter, "--gtest_brief=1"] +
                        (["--gtest_fail_fast"] if A.fail_fast else []), timeout=A.timeout)
                Failed = [T for T in failed_tests(R.stdout) if not T.startswith("Determinism.GoldenStateHashes")]
                G = run([Binary, "--gtest_filter=" + GOLDENS, "--gtest_brief=1"], timeout=A.timeout)
                Golden = "caught" if failed_tests(G.stdout) else ("skipped" if "SKIPPED" in G.stdout else "passes")
                if R.returncode != 0 and not Failed:
                    Failed = [f"crash (exit {R.returncode})"]
                Verdict = "caught" if Failed else "NOT CAUGHT"
                By = ", ".join(Failed[:3]) + (f" (+{len(Failed) - 3})" if len(Failed) > 3 else "") if Failed else "-"
        except subprocess.TimeoutExpired:
            Verdict, By, Golden = "timeout", "-", "-"
        finally:
            with open(Path, "w", encoding="utf-8") as H:
                H.write(Text)
        Rows.append((N, File, What, Verdict, By, Golden, time.time() - Start))
        print(f"[{N}] {What}: {Verdict} by {By}; goldens {Golden} ({time.time() - Start:.0f} s)", flush=True)
    # The unmutated binary again.
    run(["nice", "cmake", "--build", A.build, "--target", "physics_tests"], timeout=A.timeout)

    Judged = [R for R in Rows if R[3] in ("caught", "NOT CAUGHT")]
    Caught = sum(1 for R in Judged if R[3] == "caught")
    Lines = ["| # | file | mutation | by a test other than the goldens | caught by | goldens |",
             "|---|---|---|---|---|---|"]
    for N, File, What, Verdict, By, Golden, _ in Rows:
        Lines.append(f"| {N} | {File.split('/')[-1]} | {What} | {Verdict} | {By} | {Golden} |")
    Lines.append("")
    Lines.append(f"Caught by a test other than the goldens: {Caught} of {len(Judged)} mutants"
                 f" ({100.0 * Caught / max(1, len(Judged)):.0f} %).")
    Table = "\n".join(Lines)
    print(Table)
    if A.report:
        os.makedirs(os.path.dirname(os.path.abspath(A.report)), exist_ok=True)
        with open(A.report, "w", encoding="utf-8") as H:
            H.write(Table + "\n")
    return 0 if Caught == len(Judged) else 1


if __name__ == "__main__":
    sys.exit(main())
