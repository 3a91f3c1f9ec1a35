// AcresSessionLog.h: the session log (spec: "the HUD, the session log and the tests show it"; columns:
// Docs/Outputs.md, "Session log columns"), the one writer of the headless drive and the pawn. It formats text only;
// the caller writes it (the drive through its atomic output file, the pawn through FAcresSessionLogFile).
// One row per wheel (FL, FR, RL, RR) at the end of a step. No NaN or Inf is ever printed: a non-finite value is
// written as an empty cell (CSV's missing value) and counted (NonFiniteCells).
#pragma once

#include "AcresWheelGround.h"

#include <array>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace Acres
{
struct FVehicleWheels;
struct FWheelStepOutput;

/// One row of the session log: one wheel at the end of a step. Units as the columns.
struct FSessionLogRow
{
    double TimeS = 0.0;             ///< time_s [s]
    int Wheel = 0;                  ///< 0 .. 3: FL, FR, RL, RR
    double XM = 0.0, YM = 0.0;      ///< x_m, y_m [m] the contact point, world frame
    int SurfaceIndex = 0;           ///< surface_index
    int Selection = MappedSurfaceIndex; ///< selection
    std::string SoilClass;          ///< soil_class: the class id, "legacy", "hard"
    double Theta = 0.0;             ///< theta [m^3/m^3]
    double Se = 0.0;                ///< se [-]
    double DensityKgM3 = 0.0;       ///< density_kg_m3
    double ConeIndexPa = 0.0;       ///< cone_index_pa
    double SinkageM = 0.0;          ///< sinkage_m
    double RutM = 0.0;              ///< rut_m
    double LoadN = 0.0;             ///< load_n
    double Slip = 0.0;              ///< slip
    double FxN = 0.0, FyN = 0.0;    ///< fx_n, fy_n
    double SpeedMS = 0.0;           ///< speed_m_s: the vehicle's forward speed u
    double RollRad = 0.0;           ///< roll_deg (optional column): + left side up
    double PitchRad = 0.0;          ///< pitch_deg (optional column): + nose down
};

/// The soil_class label of a wheel's ground: the class of the soil library, "legacy", or "hard".
const char* SoilColumnLabel(const FWheelGround& G);
/// The row of wheel I from a step's results (the runtime's or the host's: ground, prepared wheel, forces, contact).
FSessionLogRow SessionLogRowOf(int I, double TimeS, const FWheelGround& Ground, const FWheelStepOutput& Last,
                               const FPoint2& Contact, double SpeedMS);

class FAcresSessionLog
{
public:
    /// bRollPitch adds the columns roll_deg and pitch_deg after speed_m_s (a host with a rigid body that rolls).
    explicit FAcresSessionLog(bool bInRollPitch = false) : bRollPitch(bInRollPitch) {}

    /// The '#' lines that start the file (the tools: version, git commit, command), each "# " + line.
    static std::string Preamble(const std::vector<std::string>& Lines);
    /// The header line (with its newline).
    std::string Header() const;
    /// One row (with its newline). A non-finite number is an empty cell, counted in NonFiniteCells.
    std::string Row(const FSessionLogRow& R);
    bool HasRollPitch() const { return bRollPitch; }
    uint64_t NonFiniteCells() const { return NonFinite; }

private:
    void Number(std::string& Out, double V, int Decimals);
    bool bRollPitch = false;
    uint64_t NonFinite = 0;
};

/// The session log as a file (the pawn's): opened, written row by row, closed; errors are kept, not thrown.
class FAcresSessionLogFile
{
public:
    FAcresSessionLogFile() = default;
    FAcresSessionLogFile(const FAcresSessionLogFile&) = delete;
    FAcresSessionLogFile& operator=(const FAcresSessionLogFile&) = delete;
    ~FAcresSessionLogFile() { Close(); }
    /// Creates (replaces) Path and writes the preamble and the header; false with Error set when it cannot.
    bool Open(const std::string& Path, const std::vector<std::string>& PreambleLines, bool bRollPitch,
              std::string& Error);
    /// Writes the rows; false (and the log stops) after the first failed write.
    bool Write(const std::array<FSessionLogRow, WheelCount>& Rows);
    bool Close();
    bool IsOpen() const { return File != nullptr; }
    const std::string& Error() const { return Failure; }

private:
    FAcresSessionLog Log;
    std::FILE* File = nullptr;
    std::string Path, Failure;
};
} // namespace Acres
