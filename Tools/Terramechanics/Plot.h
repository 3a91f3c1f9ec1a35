// Plot.h: plots with gnuplot (Debian gnuplot-nox): the data go to a file beside the image, the script to gnuplot.
// No shell is involved: gnuplot is started by posix_spawnp with an argument vector and reads its script from a
// file; every string written into the script (paths, titles, labels) goes through GnuplotQuote.
#pragma once

#include <optional>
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
    /// Extra gnuplot commands (ranges, keys); may hold the plot command itself. This is script text written by the
    /// program: any path or user text in it must be quoted with GnuplotQuote or GnuplotQuoteText.
    std::string Extra;
    int WidthPx = 900, HeightPx = 600;
};

/// A path as a gnuplot string literal: in single quotes, where gnuplot does no backquote, macro (@) or backslash
/// substitution, with each ' doubled (gnuplot's one escape there). nullopt for a path that no gnuplot string can
/// hold: empty, or with a control character (newline, carriage return, NUL, ...), which would end the command.
std::optional<std::string> GnuplotQuote(const std::string& Path);
/// Text (a title, a label) as a gnuplot string literal: as GnuplotQuote, control characters become spaces.
std::string GnuplotQuoteText(const std::string& Text);
/// The reason a path cannot be used for a plot (a control character), or nullopt.
std::optional<std::string> CheckPlotPath(const std::string& Path);

/// Renders a PNG with gnuplot. False with a message when gnuplot is missing or fails, when a path cannot be quoted
/// for gnuplot, or when the PNG is not a whole PNG file afterwards (a full disk cuts it short).
bool RenderPlot(const FPlot& Plot, const std::string& PngPath, std::string& Error);
/// True when an executable gnuplot is on the PATH (searched here, no shell).
bool HaveGnuplot();
} // namespace Acres::Tools
