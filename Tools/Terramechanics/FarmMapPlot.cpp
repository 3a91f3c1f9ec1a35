#include "FarmMapPlot.h"

#include "OutputFile.h"
#include "Plot.h"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <fmt/os.h>
#include <stdexcept>

namespace Acres::Tools
{
namespace
{
// A grid of at most MaxCells per axis over the box, with cells of at least MinCellM.
struct FGrid
{
    double CellM = 0;
    int64_t Columns = 0, Rows = 0;
};

FGrid GridOver(const FMapBox& Box, double MinCellM, int64_t MaxCells)
{
    const double Extent = std::max(Box.MaxX - Box.MinX, Box.MaxY - Box.MinY);
    FGrid G;
    G.CellM = std::max(MinCellM, Extent / static_cast<double>(MaxCells));
    G.Columns = std::max<int64_t>(1, static_cast<int64_t>(std::ceil((Box.MaxX - Box.MinX) / G.CellM)));
    G.Rows = std::max<int64_t>(1, static_cast<int64_t>(std::ceil((Box.MaxY - Box.MinY) / G.CellM)));
    return G;
}

// The image of a grid at equal aspect (1 m east = 1 m north on the page), with a fixed colour range.
void RenderGrid(FPlotText&& Data, const std::string& Png, const FMapBox& Box, double CbMin, double CbMax, const std::string& CbLabel,
                const std::string& Palette, const std::string& Title)
{
    FPlot Plot;
    Plot.Title = Title;
    Plot.XLabel = "x east [m]";
    Plot.YLabel = "y north [m]";
    Plot.DataText = std::move(Data.Text);
    Plot.DataPath = Png + ".dat";
    Plot.Series = {{CbLabel, 1, 2, "image", "x1y1", "1:2:3"}};
    Plot.Extra = fmt::format("set size ratio -1\nset xrange [{:.3f}:{:.3f}]\nset yrange [{:.3f}:{:.3f}]\n"
                             "set cbrange [{}:{}]\nset palette defined ({})\nset cblabel '{}'\nset key off\n"
                             "set format y '%.0f'",
                             Box.MinX, Box.MaxX, Box.MinY, Box.MaxY, CbMin, CbMax, Palette, CbLabel);
    // The page follows the box's aspect (within 1:3 .. 3:1 of the plot area; gnuplot keeps the aspect exact).
    const double Aspect = std::clamp((Box.MaxY - Box.MinY) / std::max(1e-9, Box.MaxX - Box.MinX), 1.0 / 3.0, 3.0);
    Plot.WidthPx = 1200;
    Plot.HeightPx = static_cast<int>(std::clamp(1000.0 * Aspect + 160.0, 360.0, 1400.0));
    std::string Error;
    if (!RenderPlot(Plot, Png, Error))
        throw std::runtime_error(Error);
}

// A box at least a quarter as tall as it is wide (and the other way round): a straight drive stays readable at
// equal aspect.
FMapBox Padded(FMapBox B)
{
    const double W = B.MaxX - B.MinX, H = B.MaxY - B.MinY;
    if (H < 0.25 * W)
        B.MinY -= 0.5 * (0.25 * W - H), B.MaxY += 0.5 * (0.25 * W - H);
    else if (W < 0.25 * H)
        B.MinX -= 0.5 * (0.25 * H - W), B.MaxX += 0.5 * (0.25 * H - W);
    return B;
}

constexpr const char* SoilPalette = "0 '#f2ead8', 0.3 '#c8a46e', 0.7 '#7a4a1c', 1.0 '#2b1a08'";
} // namespace

bool RuttedBox(const FRutMap& Ruts, double MarginM, FMapBox& Out)
{
    bool bAny = false;
    const double ChunkM = FRutMap::ChunkCells * RutCellM;
    for (const auto& [Key, C] : Ruts.AllChunks())
    {
        if (std::none_of(std::begin(C.Depth), std::end(C.Depth), [](uint16_t D) { return D > 0; }))
            continue;
        int64_t Cx = 0, Cy = 0;
        FRutMap::ChunkCoords(Key, Cx, Cy);
        const double X0 = static_cast<double>(Cx) * ChunkM, Y0 = static_cast<double>(Cy) * ChunkM;
        if (!bAny)
            Out = {X0, Y0, X0 + ChunkM, Y0 + ChunkM};
        Out.MinX = std::min(Out.MinX, X0), Out.MinY = std::min(Out.MinY, Y0);
        Out.MaxX = std::max(Out.MaxX, X0 + ChunkM), Out.MaxY = std::max(Out.MaxY, Y0 + ChunkM);
        bAny = true;
    }
    if (bAny)
        Out.MinX -= MarginM, Out.MinY -= MarginM, Out.MaxX += MarginM, Out.MaxY += MarginM;
    return bAny;
}

void RenderRutMap(const FRutMap& Ruts, const FMapBox& InBox, double ScaleCm, const std::string& Png,
                  const std::string& Title)
{
    const FMapBox Box = Padded(InBox);
    const FGrid G = GridOver(Box, RutCellM, 1000);
    FPlotText Out;
    {
        Out.print("# x_m y_m rut_cm (cells of {:.2f} m; the deepest rut cell in each)\n", G.CellM);
        const int Sub = std::max(1, static_cast<int>(std::lround(G.CellM / RutCellM)));
        for (int64_t R = 0; R < G.Rows; ++R)
        {
            for (int64_t C = 0; C < G.Columns; ++C)
            {
                const double X = Box.MinX + (static_cast<double>(C) + 0.5) * G.CellM;
                const double Y = Box.MinY + (static_cast<double>(R) + 0.5) * G.CellM;
                double Depth = 0.0;
                for (int I = 0; I < Sub; ++I)
                    for (int J = 0; J < Sub; ++J)
                        Depth = std::max(Depth, Ruts.DepthAt(X + (I + 0.5 - 0.5 * Sub) * RutCellM,
                                                             Y + (J + 0.5 - 0.5 * Sub) * RutCellM));
                Out.print("{:.3f} {:.3f} {:.3f}\n", X, Y, Depth * 100.0);
            }
            Out.print("\n");
        }
    }
    RenderGrid(std::move(Out), Png, Box, 0.0, ScaleCm, "rut depth [cm]", SoilPalette, Title);
}

bool ParseFarmMapKind(const std::string& Name, EFarmMapKind& Out)
{
    for (EFarmMapKind K : {EFarmMapKind::Water, EFarmMapKind::Density, EFarmMapKind::ConeIndex, EFarmMapKind::Ruts})
        if (Name == FarmMapKindName(K))
        {
            Out = K;
            return true;
        }
    return false;
}

const char* FarmMapKindName(EFarmMapKind Kind)
{
    switch (Kind)
    {
    case EFarmMapKind::Water: return "water";
    case EFarmMapKind::Density: return "density";
    case EFarmMapKind::ConeIndex: return "cone-index";
    case EFarmMapKind::Ruts: return "ruts";
    }
    return "?";
}

void RenderFarmMap(EFarmMapKind Kind, const FGroundContext& Ground, const FAcresFarmRuntime& Farm, double MaxSinkageM,
                   const FMapBox& Box, double RutScaleCm, const std::string& Png, const std::string& Title)
{
    if (Kind == EFarmMapKind::Ruts)
        return RenderRutMap(Farm.Ruts(), Box, RutScaleCm, Png, Title);
    // Hard ground is written one colour step below the range and drawn grey (the palette's first tenth).
    double Lo = 0, Hi = 0;
    std::string Label;
    if (Kind == EFarmMapKind::Water)
        Lo = 0.0, Hi = 0.5, Label = "water content theta [m^3/m^3]";
    else if (Kind == EFarmMapKind::Density)
        Lo = 1.0, Hi = 1.8, Label = "dry density [Mg/m^3]";
    else
        Lo = 0.0, Hi = 5.0, Label = "cone index [MPa]";
    const double Hard = Lo - 0.1 * (Hi - Lo) / 0.9;
    const FGrid G = GridOver(Box, Kind == EFarmMapKind::Water ? WaterCellM : 0.5, 800);
    FPlotText Out;
    {
        Out.print("# x_m y_m {} (cells of {:.2f} m; {:.3f}: hard ground)\n",
                  Kind == EFarmMapKind::Water ? "theta" : Kind == EFarmMapKind::Density ? "density_mg_m3" : "cone_index_mpa",
                  G.CellM, Hard);
        for (int64_t R = 0; R < G.Rows; ++R)
        {
            for (int64_t C = 0; C < G.Columns; ++C)
            {
                const double X = Box.MinX + (static_cast<double>(C) + 0.5) * G.CellM;
                const double Y = Box.MinY + (static_cast<double>(R) + 0.5) * G.CellM;
                double Value = Hard;
                if (Kind == EFarmMapKind::Water)
                {
                    const double Fx = (X - Farm.OriginXM()) / WaterCellM, Fy = (Y - Farm.OriginYM()) / WaterCellM;
                    if (Fx >= 0 && Fy >= 0 && Fx < Farm.Width() && Fy < Farm.Height())
                    {
                        const auto Cc = static_cast<uint32_t>(Fx), Cr = static_cast<uint32_t>(Fy);
                        if (Farm.CellClass(Cc, Cr))
                            Value = Farm.CellTheta(Cc, Cr);
                    }
                }
                else
                {
                    const FWheelGround W = GroundUnderWheel(Ground, X, Y, X, Y, MaxSinkageM);
                    if (W.Sample.Model == EGroundModel::SoilLibrary)
                        Value = Kind == EFarmMapKind::Density ? W.Sample.Soil.DensityKgM3 / 1000.0
                                                              : W.Sample.Soil.ConeIndexPa / 1e6;
                }
                Out.print("{:.3f} {:.3f} {:.4f}\n", X, Y, std::isfinite(Value) ? Value : Hard);
            }
            Out.print("\n");
        }
    }
    const std::string Palette = Kind == EFarmMapKind::Water
                                    ? "0 '#999999', 0.0999 '#999999', 0.1 '#f7fbff', 0.55 '#6baed6', 1 '#08306b'"
                                    : "0 '#999999', 0.0999 '#999999', 0.1 '#fff5eb', 0.55 '#fd8d3c', 1 '#7f2704'";
    RenderGrid(std::move(Out), Png, Box, Hard, Hi, Label, Palette, Title + " (grey: hard ground)");
}
} // namespace Acres::Tools
