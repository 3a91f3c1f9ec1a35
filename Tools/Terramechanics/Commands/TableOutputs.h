// TableOutputs.h: the --csv and --plot files of the subcommands that print a table (soil-state, soil-table, tyre,
// hard): written whole through FOutputFile (a failed write is an error naming the file), their folder created.
#pragma once

#include "Commands.h"
#include "OutputFile.h"
#include "Plot.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fmt/core.h>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace Acres::Cli
{
/// Writes Text to Path (its folder created) and says so on Info ("wrote PATH"); a CSV (bCsv) starts with the '#'
/// lines of CsvPreamble.
inline void WriteOutput(const std::string& Path, const std::string& Text, std::FILE* Info, bool bCsv = false)
{
    if (const auto Dir = std::filesystem::path(Path).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
    auto Out = Tools::OutputFile(Path);
    if (bCsv)
        Out.print("{}", Tools::CsvPreamble());
    Out.print("{}", Text);
    Out.close(); // a full disk is an error naming the file (exit 1)
    fmt::print(Info, "wrote {}\n", Path);
}

/// A number of a CSV or a plot's data: the shortest text that reads back to the same double; never inf or nan.
inline std::string TableNumber(double V) { return std::isfinite(V) ? fmt::format("{}", V) : std::string("0"); }

/// A flat JSON object as a CSV of one row: its scalar keys as the header, their values below (nested keys skipped).
inline std::string JsonObjectCsv(const nlohmann::json& J)
{
    std::string Header, Row;
    for (auto It = J.begin(); It != J.end(); ++It)
    {
        if (It.value().is_structured())
            continue;
        Header += (Header.empty() ? "" : ",") + It.key();
        const std::string V = It.value().is_string() ? It.value().get<std::string>()
                              : It.value().is_number() ? TableNumber(It.value().get<double>())
                                                       : It.value().dump();
        Row += (Row.empty() ? "" : ",") + V;
    }
    return Header + "\n" + Row + "\n";
}

/// A table of numbers (Columns, Rows of the same width) as CSV text.
inline std::string TableCsv(const std::vector<std::string>& Columns, const std::vector<std::vector<double>>& Rows)
{
    std::string Text;
    for (size_t I = 0; I < Columns.size(); ++I)
        Text += (I ? "," : "") + Columns[I];
    Text += "\n";
    for (const std::vector<double>& R : Rows)
    {
        for (size_t I = 0; I < R.size(); ++I)
            Text += (I ? "," : "") + TableNumber(R[I]);
        Text += "\n";
    }
    return Text;
}

/// A PNG of a table (--plot PATH): column 1 against each of Series (1-based columns of Rows), data in PATH.dat.
/// Refuses a path gnuplot cannot take (exit 2); a missing gnuplot is an error (exit 1), since the plot was asked.
/// A --plot path made ready: refused (exit 2) when gnuplot cannot take it, its folder made.
inline void PreparePlotPath(const std::string& Png)
{
    if (const auto Why = Tools::CheckPlotPath(Png))
        throw FUsageError("--plot " + Png + ": " + *Why);
    if (const auto Dir = std::filesystem::path(Png).parent_path(); !Dir.empty())
        std::filesystem::create_directories(Dir);
}

inline void PlotTable(const std::string& Png, Tools::FPlot Plot, const std::vector<std::string>& Columns,
                      const std::vector<std::vector<double>>& Rows, std::FILE* Info)
{
    PreparePlotPath(Png);
    Tools::FPlotText Out;
    {
        std::string Header = "#";
        for (const std::string& C : Columns)
            Header += " " + C;
        Out.print("{}\n", Header);
        for (const std::vector<double>& R : Rows)
        {
            std::string Line;
            for (size_t I = 0; I < R.size(); ++I)
                Line += (I ? " " : "") + TableNumber(R[I]);
            Out.print("{}\n", Line);
        }
    }
    Plot.DataText = std::move(Out.Text);
    Plot.DataPath = Png + ".dat";
    std::string Error;
    if (!Tools::RenderPlot(Plot, Png, Error))
        throw std::runtime_error("no plot: " + Error);
    fmt::print(Info, "wrote {}\n", Png);
}
} // namespace Acres::Cli
