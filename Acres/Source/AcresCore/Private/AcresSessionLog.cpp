#include "AcresSessionLog.h"

#include "AcresVehicleStep.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace Acres
{
const char* SoilColumnLabel(const FWheelGround& G)
{
    switch (G.Sample.Model)
    {
    case EGroundModel::SoilLibrary: return G.Class ? G.Class->Id : "";
    case EGroundModel::LegacySoil: return "legacy";
    case EGroundModel::Hard: break;
    }
    return "hard";
}

FSessionLogRow SessionLogRowOf(int I, double TimeS, const FWheelGround& G, const FWheelStepOutput& Last,
                               const FPoint2& Contact, double SpeedMS)
{
    const FPreparedWheel& P = Last.Prepared[I];
    const FWheelForces& F = Last.Forces[I];
    const bool bSoil = G.Sample.Model == EGroundModel::SoilLibrary;
    FSessionLogRow R;
    R.TimeS = TimeS;
    R.Wheel = I;
    R.XM = Contact.X, R.YM = Contact.Y;
    R.SurfaceIndex = G.Surface.Template ? G.Surface.Template->Index : -1;
    R.Selection = G.Surface.Template ? G.Surface.SelectionIndex() : -1;
    R.SoilClass = SoilColumnLabel(G);
    R.Theta = G.Sample.Theta;
    R.Se = bSoil ? G.Sample.Soil.EffectiveSaturation : 0.0;
    R.DensityKgM3 = bSoil ? G.Sample.Soil.DensityKgM3 : 0.0;
    R.ConeIndexPa = bSoil ? G.Sample.Soil.ConeIndexPa : 0.0;
    R.SinkageM = P.WheelDepthM;
    R.RutM = G.Sample.RutDepthM;
    R.LoadN = P.LoadN;
    R.Slip = F.SlipValue;
    R.FxN = F.LongitudinalForceN, R.FyN = F.LateralForceN;
    R.SpeedMS = SpeedMS;
    return R;
}

std::string FAcresSessionLog::Preamble(const std::vector<std::string>& Lines)
{
    std::string Out;
    for (const std::string& L : Lines)
        Out += "# " + L + "\n";
    return Out;
}

std::string FAcresSessionLog::Header() const
{
    std::string H = "time_s,wheel,x_m,y_m,surface_index,selection,soil_class,theta,se,density_kg_m3,cone_index_pa,"
                    "sinkage_m,rut_m,load_n,slip,fx_n,fy_n,speed_m_s";
    if (bRollPitch)
        H += ",roll_deg,pitch_deg";
    return H + "\n";
}

void FAcresSessionLog::Number(std::string& Out, double V, int Decimals)
{
    Out += ',';
    if (!std::isfinite(V))
    {
        ++NonFinite; // never "nan" or "inf": an empty cell
        return;
    }
    char Buffer[64];
    std::snprintf(Buffer, sizeof Buffer, "%.*f", Decimals, V);
    Out += Buffer;
}

std::string FAcresSessionLog::Row(const FSessionLogRow& R)
{
    static constexpr const char* Names[WheelCount] = {"FL", "FR", "RL", "RR"};
    std::string Out;
    Out.reserve(160);
    Number(Out, R.TimeS, 4);
    Out.erase(0, 1); // the first cell has no comma before it
    Out += ',';
    Out += R.Wheel >= 0 && R.Wheel < WheelCount ? Names[R.Wheel] : "?";
    Number(Out, R.XM, 3);
    Number(Out, R.YM, 3);
    Out += ',' + std::to_string(R.SurfaceIndex) + ',' + std::to_string(R.Selection) + ',' + R.SoilClass;
    Number(Out, R.Theta, 5);
    Number(Out, R.Se, 4);
    Number(Out, R.DensityKgM3, 1);
    Number(Out, R.ConeIndexPa, 0);
    Number(Out, R.SinkageM, 6);
    Number(Out, R.RutM, 6);
    Number(Out, R.LoadN, 1);
    Number(Out, R.Slip, 5);
    Number(Out, R.FxN, 1);
    Number(Out, R.FyN, 1);
    Number(Out, R.SpeedMS, 4);
    if (bRollPitch)
    {
        Number(Out, R.RollRad * 180.0 / 3.14159265358979323846, 3);
        Number(Out, R.PitchRad * 180.0 / 3.14159265358979323846, 3);
    }
    return Out + "\n";
}

bool FAcresSessionLogFile::Open(const std::string& InPath, const std::vector<std::string>& PreambleLines,
                                bool bRollPitch, std::string& Error)
{
    Close();
    Path = InPath;
    Failure.clear();
    Log = FAcresSessionLog(bRollPitch);
    if (const std::filesystem::path Dir = std::filesystem::path(Path).parent_path(); !Dir.empty())
    {
        std::error_code Ignored; // a folder that cannot be made fails the open below, which names the file
        std::filesystem::create_directories(Dir, Ignored);
    }
    File = std::fopen(Path.c_str(), "w");
    if (!File)
    {
        Error = Failure = Path + ": cannot open for writing: " + std::strerror(errno);
        return false;
    }
    const std::string Head = FAcresSessionLog::Preamble(PreambleLines) + Log.Header();
    if (std::fwrite(Head.data(), 1, Head.size(), File) != Head.size())
    {
        Error = Failure = Path + ": write failed: " + std::strerror(errno);
        std::fclose(File);
        File = nullptr;
        return false;
    }
    return true;
}

bool FAcresSessionLogFile::Write(const std::array<FSessionLogRow, WheelCount>& Rows)
{
    if (!File)
        return false;
    std::string Text;
    for (const FSessionLogRow& R : Rows)
        Text += Log.Row(R);
    if (std::fwrite(Text.data(), 1, Text.size(), File) != Text.size())
    {
        Failure = Path + ": write failed: " + std::strerror(errno);
        std::fclose(File);
        File = nullptr;
        return false;
    }
    return true;
}

bool FAcresSessionLogFile::Close()
{
    if (!File)
        return Failure.empty();
    const bool bOk = std::fclose(File) == 0;
    File = nullptr;
    if (!bOk && Failure.empty())
        Failure = Path + ": close failed: " + std::strerror(errno);
    return bOk && Failure.empty();
}
} // namespace Acres
