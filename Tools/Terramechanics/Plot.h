// Plot.h: plots with gnuplot (Debian gnuplot-nox): the data go to a file beside the image, the script to gnuplot.
#pragma once

#include <string>
#include <vector>

namespace Acres::Tools
{
struct FPlotSeries
{
    std::string Title;
    int XColumn = 1, YColumn = 2;   ///< 1-based columns of the data file
    std::string Style = "linespoints";
    std::string Axis = "x1y1";
    std::string Using;              ///< a using clause instead of X:Y (e.g. "1:2:3" for an image)
    int Index = -1;                 ///< the data block of the file (gnuplot's index; blocks two blank lines apart), -1 all
};

struct FPlot
{
    std::string Title, XLabel, YLabel, Y2Label;
    std::string DataPath;           ///< whitespace-separated columns, '#' header
    std::vector<FPlotSeries> Series;
    std::string Extra;              ///< extra gnuplot commands (ranges, keys); may hold the plot command itself
    int WidthPx = 900, HeightPx = 600;
};

/// Renders a PNG with gnuplot. False with a message when gnuplot is missing or fails.
bool RenderPlot(const FPlot& Plot, const std::string& PngPath, std::string& Error);
/// True when the gnuplot program is on the PATH.
bool HaveGnuplot();
} // namespace Acres::Tools
