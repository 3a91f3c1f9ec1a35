// OutputFile.h: a text output (CSV, log, plot data) that reports a failed write instead of aborting.
// fmt::output_file flushes in its destructor and throws there on a full disk, which ends the program by
// std::terminate (SIGABRT) before anything else is saved. FOutputFile records the first error, stops writing, and
// reports it by Close (a message naming the file), so that a caller can still save other things first.
// A regular target (or a new one) is written to a fresh temporary file beside it (mkstemp, AcresFileIO's short
// pattern, mode 0666 & ~umask) and renamed over it by Close: a killed run leaves the old file whole, never a file
// cut mid-row. The temporary is flock'ed while it is written, so that one left by a killed run (unlocked, over a
// minute old) is told from one being written and removed. A device or a FIFO (/dev/stdout) is written in place.
// CsvPreamble: the '#' lines that every CSV of the tools starts with.
#pragma once

#include "AcresFileIO.h"
#include "Version.h"

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fmt/core.h>
#include <stdexcept>
#include <string>
#include <filesystem>
#include <fstream>
#include <sys/file.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>
#include <utility>

namespace Acres::Tools
{
class FOutputFile
{
public:
    explicit FOutputFile(std::string InPath) : Path(std::move(InPath))
    {
        struct stat St{};
        if (::stat(Path.c_str(), &St) == 0 && S_ISDIR(St.st_mode))
        {
            Failure = Path + ": is a folder";
            return;
        }
        if (::stat(Path.c_str(), &St) == 0 && !S_ISREG(St.st_mode))
        {
            File = std::fopen(Path.c_str(), "w"); // a device or a FIFO: written, never renamed over
            if (!File)
                Failure = Path + ": cannot open for writing: " + std::strerror(errno);
            return;
        }
        RemoveStaleTemps(Path);
        std::string Pattern = AtomicTempPattern(Path);
        const int Fd = ::mkostemp(Pattern.data(), O_CLOEXEC); // O_EXCL: never an existing file or a planted link
        if (Fd < 0)
        {
            Failure = Path + ": cannot create a temporary file beside it: " + std::strerror(errno);
            return;
        }
        (void)::flock(Fd, LOCK_EX | LOCK_NB); // held until the rename: this temporary is alive
        (void)::fchmod(Fd, 0666 & ~CurrentUmask());
        File = ::fdopen(Fd, "w");
        if (!File)
        {
            Failure = Path + ": cannot open for writing: " + std::strerror(errno);
            ::close(Fd);
            ::unlink(Pattern.c_str());
            return;
        }
        Temp = Pattern;
    }
    FOutputFile(const FOutputFile&) = delete;
    FOutputFile& operator=(const FOutputFile&) = delete;
    ~FOutputFile()
    {
        if (File)
            std::fclose(File); // errors were reported by Close, or are lost with an exception already under way
        if (!Temp.empty())
            ::unlink(Temp.c_str()); // not closed: the old file stays whole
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
            if (!Temp.empty() && Failure.empty() && ::fsync(::fileno(File)) != 0)
                Failure = Path + ": write failed: " + std::strerror(errno);
            if (std::fclose(File) != 0 && Failure.empty())
                Failure = Path + ": close failed: " + std::strerror(errno);
            File = nullptr;
            if (!Temp.empty())
            {
                if (Failure.empty() && std::rename(Temp.c_str(), Path.c_str()) != 0)
                    Failure = Path + ": cannot rename its temporary file over it: " + std::strerror(errno);
                if (!Failure.empty())
                    ::unlink(Temp.c_str()); // the old file stays whole
                Temp.clear();
            }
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

    /// The process's umask, read without changing it (/proc/self/status; umask() twice is not thread-safe).
    static mode_t CurrentUmask()
    {
        std::ifstream In("/proc/self/status");
        for (std::string Line; std::getline(In, Line);)
            if (Line.rfind("Umask:", 0) == 0)
                return static_cast<mode_t>(std::stoul(Line.substr(6), nullptr, 8));
        return 022;
    }

    /// Temporaries of Path's pattern that no live writer holds (flock free) and over a minute old: removed.
    static void RemoveStaleTemps(const std::string& Target)
    {
        std::string Prefix = AtomicTempPattern(Target);
        Prefix.resize(Prefix.size() - 6); // without XXXXXX
        const std::filesystem::path Folder = std::filesystem::path(Prefix).parent_path();
        const std::string Stem = std::filesystem::path(Prefix).filename().string();
        std::error_code Ec;
        const auto Now = std::filesystem::file_time_type::clock::now();
        for (const auto& E : std::filesystem::directory_iterator(Folder.empty() ? "." : Folder, Ec))
        {
            const std::string Name = E.path().filename().string();
            if (Name.size() != Stem.size() + 6 || Name.compare(0, Stem.size(), Stem) != 0 ||
                E.symlink_status(Ec).type() != std::filesystem::file_type::regular)
                continue;
            if (Now - E.last_write_time(Ec) < std::chrono::minutes(1) || Ec)
                continue;
            const int Fd = ::open(E.path().c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
            if (Fd < 0)
                continue;
            if (::flock(Fd, LOCK_EX | LOCK_NB) == 0)
                ::unlink(E.path().c_str());
            ::close(Fd);
        }
    }

private:
    std::string Path, Temp;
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
