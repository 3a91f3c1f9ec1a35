// Plot.h: plots with gnuplot (Debian gnuplot-nox). No shell is involved: gnuplot is started by posix_spawn with an
// argument vector. gnuplot reads and writes only files in a private folder made by mkdtemp (0700) whose files are
// made by mkstemp: its script, its data and its PNG; the PNG is then copied to its target, and the data and the
// script kept beside it (PNG.dat, PNG.gp, for reproducibility), all three by WriteFileAtomic. gnuplot thus never sees
// a user's path (a name starting with '$' is a datablock to gnuplot, '<' a shell command, '|' a pipe).
#pragma once

#include <fmt/format.h>
#include <iterator>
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
    std::string DataText;           ///< the data: whitespace-separated columns, '#' header
    std::string DataPath;           ///< where the data are kept (written atomically), empty for nowhere
    bool bKeepScript = true;        ///< keep the script as PNG.gp (paths: the PNG's and DataPath), atomically
    std::vector<FPlotSeries> Series;
    /// Extra gnuplot commands (ranges, keys); may hold the plot command itself. This is script text written by the
    /// program: any path or user text in it must be quoted with GnuplotQuote or GnuplotQuoteText.
    std::string Extra;
    int WidthPx = 900, HeightPx = 600;
};

/// Text built in memory with the print of FOutputFile (the data of a plot).
struct FPlotText
{
    std::string Text;
    template <typename... T>
    void print(fmt::format_string<T...> Format, T&&... Args)
    {
        fmt::format_to(std::back_inserter(Text), Format, std::forward<T>(Args)...);
    }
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
/// for gnuplot, when the PNG is not a whole PNG file afterwards (a full disk cuts it short), or when a target cannot
/// be written safely (a symlink, a FIFO or a device planted there is refused, never followed or opened).
bool RenderPlot(const FPlot& Plot, const std::string& PngPath, std::string& Error);
/// True when an executable gnuplot is on the PATH (searched here, no shell).
bool HaveGnuplot();
} // namespace Acres::Tools
