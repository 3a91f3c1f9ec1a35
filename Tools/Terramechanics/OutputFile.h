// OutputFile.h: a text output (CSV, log, plot data) that reports a failed write instead of aborting.
// fmt::output_file flushes in its destructor and throws there on a full disk, which ends the program by
// std::terminate (SIGABRT) before anything else is saved. FOutputFile records the first error, stops writing, and
// reports it by Close (a message naming the file), so that a caller can still save other things first.
// CsvPreamble: the '#' lines that every CSV of the tools starts with.
#pragma once

#include "Version.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fmt/core.h>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>

namespace Acres::Tools
{
class FOutputFile
{
public:
    explicit FOutputFile(std::string InPath) : Path(std::move(InPath))
    {
        File = std::fopen(Path.c_str(), "w");
        if (!File)
            Failure = Path + ": cannot open for writing: " + std::strerror(errno);
    }
    FOutputFile(const FOutputFile&) = delete;
    FOutputFile& operator=(const FOutputFile&) = delete;
    ~FOutputFile()
    {
        if (File)
            std::fclose(File); // errors were reported by Close, or are lost with an exception already under way
    }

    template <typename... T>
    void print(fmt::format_string<T...> Format, T&&... Args)
    {
        if (!File || !Failure.empty())
            return;
        try
        {
            fmt::print(File, Format, std::forward<T>(Args)...); // throws std::system_error when a write fails
        }
        catch (const std::system_error&)
        {
        }
        if (std::ferror(File))
            Failure = Path + ": write failed: " + std::strerror(errno);
    }

    /// Flushes and closes; false with the message in Error when any write failed (a full disk, ...).
    bool Close(std::string& Error)
    {
        if (File)
        {
            const bool bFlushed = std::fflush(File) == 0 && !std::ferror(File);
            if (!bFlushed && Failure.empty())
                Failure = Path + ": write failed: " + std::strerror(errno);
            if (std::fclose(File) != 0 && Failure.empty())
                Failure = Path + ": close failed: " + std::strerror(errno);
            File = nullptr;
        }
        Error = Failure;
        return Failure.empty();
    }
    /// Close, with a failure thrown as std::runtime_error (exit status 1 in main).
    void close()
    {
        std::string Error;
        if (!Close(Error))
            throw std::runtime_error(Error);
    }
    const std::string& Name() const { return Path; }

private:
    std::string Path;
    std::FILE* File = nullptr;
    std::string Failure;
};

/// Opens an output like fmt::output_file, with the error handling above.
inline FOutputFile OutputFile(const std::string& Path) { return FOutputFile(Path); }

/// The '#' lines that start every CSV the tools write (the sweep's add the point count, SweepMetadata): the version,
/// the git commit and the command as typed (Docs/Outputs.md). Readers skip lines that start with '#'.
inline std::string CsvPreamble()
{
    return fmt::format("# version: terramechanics {}\n# git commit: {}\n# command: {}\n", ToolVersion(), GitCommit,
                       CommandLine().empty() ? std::string("(none: not run from the command line)") : CommandLine());
}
} // namespace Acres::Tools
