#include "AcresFileIO.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace Acres
{
std::optional<std::string> ReadWholeFile(const std::string& Path, std::string& Error)
{
    std::ifstream In(Path, std::ios::binary);
    if (!In)
    {
        Error = Path + ": cannot open: " + std::strerror(errno);
        return std::nullopt;
    }
    std::ostringstream Buffer;
    Buffer << In.rdbuf();
    if (In.bad())
    {
        Error = Path + ": read error";
        return std::nullopt;
    }
    return Buffer.str();
}

bool WriteFileAtomic(const std::string& Path, const std::string& Contents, std::string& Error)
{
    const std::string Temp = Path + ".tmp." + std::to_string(::getpid());
    const int Fd = ::open(Temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (Fd < 0)
    {
        Error = Temp + ": cannot create: " + std::strerror(errno);
        return false;
    }
    const char* Data = Contents.data();
    size_t Left = Contents.size();
    while (Left > 0)
    {
        const ssize_t Written = ::write(Fd, Data, Left);
        if (Written < 0)
        {
            if (errno == EINTR)
                continue;
            Error = Temp + ": write failed: " + std::strerror(errno);
            ::close(Fd);
            ::unlink(Temp.c_str());
            return false;
        }
        Data += Written;
        Left -= static_cast<size_t>(Written);
    }
    if (::fsync(Fd) != 0 || ::close(Fd) != 0)
    {
        Error = Temp + ": flush failed: " + std::strerror(errno);
        ::unlink(Temp.c_str());
        return false;
    }
    if (::rename(Temp.c_str(), Path.c_str()) != 0)
    {
        Error = Path + ": rename failed: " + std::strerror(errno);
        ::unlink(Temp.c_str());
        return false;
    }
    // Make the rename itself durable.
    const std::string::size_type Slash = Path.find_last_of('/');
    const std::string Dir = Slash == std::string::npos ? "." : (Slash == 0 ? "/" : Path.substr(0, Slash));
    const int DirFd = ::open(Dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (DirFd >= 0)
    {
        ::fsync(DirFd);
        ::close(DirFd);
    }
    return true;
}
} // namespace Acres
