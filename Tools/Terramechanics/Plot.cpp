#include "Plot.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>

namespace Acres::Tools
{
bool HaveGnuplot() { return std::system("command -v gnuplot >/dev/null 2>&1") == 0; }

bool RenderPlot(const FPlot& Plot, const std::string& PngPath, std::string& Error)
{
    if (!HaveGnuplot())
    {
        Error = "gnuplot not found (install the Debian package gnuplot-nox)";
        return false;
    }
    const std::string Script = PngPath + ".gp";
    {
        std::ofstream S(Script);
        S << "set terminal pngcairo size " << Plot.WidthPx << "," << Plot.HeightPx << " noenhanced font 'DejaVu Sans,11'\n";
        S << "set output '" << PngPath << "'\n";
        S << "set title '" << Plot.Title << "'\n";
        S << "set xlabel '" << Plot.XLabel << "'\nset ylabel '" << Plot.YLabel << "'\n";
        if (!Plot.Y2Label.empty())
            S << "set y2label '" << Plot.Y2Label << "'\nset y2tics\nset ytics nomirror\n";
        S << "set grid\nset key left top\n" << Plot.Extra << "\n";
        if (!Plot.Series.empty())
            S << "plot ";
        for (size_t I = 0; I < Plot.Series.size(); ++I)
        {
            const FPlotSeries& P = Plot.Series[I];
            S << (I ? ", " : "") << "'" << Plot.DataPath << "'";
            if (P.Index >= 0)
                S << " index " << P.Index;
            S << " using ";
            if (P.Using.empty())
                S << P.XColumn << ":" << P.YColumn;
            else
                S << P.Using;
            S << " with "
              << P.Style << " axes " << P.Axis << " title '" << P.Title << "'";
        }
        S << "\n";
    }
    const std::string Command = "gnuplot '" + Script + "' 2>&1";
    FILE* Pipe = ::popen(Command.c_str(), "r");
    std::string Output;
    if (Pipe)
    {
        char Buffer[512];
        while (std::fgets(Buffer, sizeof Buffer, Pipe))
            Output += Buffer;
    }
    const int Status = Pipe ? ::pclose(Pipe) : -1;
    if (Status != 0 || !std::filesystem::exists(PngPath))
    {
        Error = "gnuplot failed on " + Script + ": " + Output;
        return false;
    }
    return true;
}
} // namespace Acres::Tools
