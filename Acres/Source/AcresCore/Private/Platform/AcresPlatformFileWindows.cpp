// AcresPlatformFileWindows.cpp: AcresPlatformFile.h on Windows: CreateFileW, LockFileEx, FlushFileBuffers and
// MoveFileExW (MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH). Paths are UTF-8, converted to UTF-16 here.
#if defined(_WIN32)
#include "../AcresPlatformFile.h"

#ifndef WIN32_LEAN_AND_MEAN
#define WIN32_LEAN_AND_MEAN
#endif
#ifndef NOMINMAX
#define NOMINMAX
#endif
#include <windows.h>

namespace Acres::PlatformFile
{
namespace
{
HANDLE Handle(const FFile& File) { return reinterpret_cast<HANDLE>(File.Native); }

std::wstring Wide(const std::string& Utf8)
{
    if (Utf8.empty())
        return std::wstring();
    const int N = ::MultiByteToWideChar(CP_UTF8, 0, Utf8.data(), static_cast<int>(Utf8.size()), nullptr, 0);
    std::wstring W(static_cast<std::size_t>(N > 0 ? N : 0), L'\0');
    if (N > 0)
        ::MultiByteToWideChar(CP_UTF8, 0, Utf8.data(), static_cast<int>(Utf8.size()), W.data(), N);
    return W;
}

std::string Reason(DWORD Code)
{
    char Buffer[256] = {};
    const DWORD N = ::FormatMessageA(FORMAT_MESSAGE_FROM_SYSTEM | FORMAT_MESSAGE_IGNORE_INSERTS, nullptr, Code, 0,
                                     Buffer, sizeof(Buffer), nullptr);
    std::string Text(Buffer, N);
    while (!Text.empty() && (Text.back() == '\n' || Text.back() == '\r' || Text.back() == ' ' || Text.back() == '.'))
        Text.pop_back();
    return (Text.empty() ? std::string("error") : Text) + " (Windows error " + std::to_string(Code) + ")";
}

// The lock's byte range: one byte far past the end of any save. Windows byte-range locks are mandatory, so a
// range inside the file would make readers fail; nothing reads here.
constexpr DWORD LockOffsetHigh = 0x7FFFFFFFu;

EKind KindOfOpen(HANDLE H)
{
    switch (::GetFileType(H))
    {
    case FILE_TYPE_CHAR:
        return EKind::CharDevice;
    case FILE_TYPE_PIPE:
        return EKind::Fifo;
    case FILE_TYPE_DISK:
        break;
    default:
        return EKind::Special;
    }
    BY_HANDLE_FILE_INFORMATION Info{};
    if (!::GetFileInformationByHandle(H, &Info))
        return EKind::Special;
    if (Info.dwFileAttributes & FILE_ATTRIBUTE_REPARSE_POINT)
        return EKind::Link;
    if (Info.dwFileAttributes & FILE_ATTRIBUTE_DIRECTORY)
        return EKind::Folder;
    return EKind::Regular;
}

bool IsMissing(DWORD Code) { return Code == ERROR_FILE_NOT_FOUND || Code == ERROR_PATH_NOT_FOUND; }
} // namespace

bool KindOf(const std::string& Path, EKind& Kind, std::string& Why)
{
    // No access asked: only the attributes and the type. FILE_FLAG_OPEN_REPARSE_POINT opens a link itself;
    // FILE_FLAG_BACKUP_SEMANTICS lets a folder open.
    const HANDLE H = ::CreateFileW(Wide(Path).c_str(), 0, FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE,
                                   nullptr, OPEN_EXISTING, FILE_FLAG_OPEN_REPARSE_POINT | FILE_FLAG_BACKUP_SEMANTICS,
                                   nullptr);
    if (H == INVALID_HANDLE_VALUE)
    {
        const DWORD Code = ::GetLastError();
        if (IsMissing(Code))
        {
            Kind = EKind::Missing;
            return true;
        }
        Why = Reason(Code);
        return false;
    }
    Kind = KindOfOpen(H);
    ::CloseHandle(H);
    return true;
}

ELock TryLockTarget(const std::string& Path, FFile& Lock, std::string& Why)
{
    const HANDLE H = ::CreateFileW(Wide(Path).c_str(), GENERIC_WRITE,
                                   FILE_SHARE_READ | FILE_SHARE_WRITE | FILE_SHARE_DELETE, nullptr, OPEN_EXISTING,
                                   FILE_ATTRIBUTE_NORMAL | FILE_FLAG_OPEN_REPARSE_POINT, nullptr);
    if (H == INVALID_HANDLE_VALUE)
    {
        const DWORD Code = ::GetLastError();
        if (IsMissing(Code))
            return ELock::NoTarget;
        if (Code == ERROR_SHARING_VIOLATION)
            return ELock::Busy; // open elsewhere without sharing write access: wait for it
        Why = "cannot open it for writing: " + Reason(Code);
        return ELock::Failed;
    }
    if (KindOfOpen(H) != EKind::Regular)
    {
        Why = "is not a regular file";
        ::CloseHandle(H);
        return ELock::Failed;
    }
    OVERLAPPED At{};
    At.OffsetHigh = LockOffsetHigh;
    if (::LockFileEx(H, LOCKFILE_EXCLUSIVE_LOCK | LOCKFILE_FAIL_IMMEDIATELY, 0, 1, 0, &At))
    {
        Lock.Native = reinterpret_cast<std::intptr_t>(H);
        return ELock::Taken;
    }
    const DWORD Code = ::GetLastError();
    ::CloseHandle(H);
    if (Code == ERROR_LOCK_VIOLATION || Code == ERROR_IO_PENDING)
        return ELock::Busy;
    Why = "cannot lock: " + Reason(Code);
    return ELock::Failed;
}

// An open file cannot be replaced on Windows, so the file under an open lock is the target.
bool LockIsOnTarget(const FFile& Lock, const std::string& /*Path*/) { return Lock.Native != -1; }

bool CreateNew(const std::string& Path, FFile& File, bool& bExists, std::string& Why)
{
    const HANDLE H = ::CreateFileW(Wide(Path).c_str(), GENERIC_WRITE, 0, nullptr, CREATE_NEW,
                                   FILE_ATTRIBUTE_NORMAL | FILE_FLAG_OPEN_REPARSE_POINT, nullptr);
    if (H == INVALID_HANDLE_VALUE)
    {
        const DWORD Code = ::GetLastError();
        bExists = Code == ERROR_FILE_EXISTS || Code == ERROR_ALREADY_EXISTS;
        Why = Reason(Code);
        return false;
    }
    bExists = false;
    File.Native = reinterpret_cast<std::intptr_t>(H);
    return true;
}

bool WriteAll(FFile& File, const char* Data, std::size_t Size, std::string& Why)
{
    while (Size > 0)
    {
        const DWORD Chunk = static_cast<DWORD>(Size < (1u << 30) ? Size : (1u << 30));
        DWORD Written = 0;
        if (!::WriteFile(Handle(File), Data, Chunk, &Written, nullptr))
        {
            Why = Reason(::GetLastError());
            return false;
        }
        Data += Written;
        Size -= Written;
    }
    return true;
}

bool FlushToDisk(FFile& File, std::string& Why)
{
    if (::FlushFileBuffers(Handle(File)))
        return true;
    Why = Reason(::GetLastError());
    return false;
}

bool Close(FFile& File, std::string& Why)
{
    if (File.Native == -1)
        return true;
    const BOOL bClosed = ::CloseHandle(Handle(File));
    File.Native = -1;
    if (bClosed)
        return true;
    Why = Reason(::GetLastError());
    return false;
}

bool ReplaceWith(const std::string& From, const std::string& To, FFile& Lock, std::string& Why)
{
    std::string Ignored;
    Close(Lock, Ignored); // closing releases the lock; a file open anywhere cannot be replaced
    // A second save that opens the target to try its lock blocks the move for a moment: try for up to 0.25 s.
    DWORD Code = 0;
    for (const ULONGLONG Until = ::GetTickCount64() + 250;;)
    {
        if (::MoveFileExW(Wide(From).c_str(), Wide(To).c_str(), MOVEFILE_REPLACE_EXISTING | MOVEFILE_WRITE_THROUGH))
            return true;
        Code = ::GetLastError();
        if ((Code != ERROR_ACCESS_DENIED && Code != ERROR_SHARING_VIOLATION) || ::GetTickCount64() >= Until)
            break;
        ::Sleep(10);
    }
    Why = Reason(Code);
    return false;
}

void Remove(const std::string& Path) { ::DeleteFileW(Wide(Path).c_str()); }

void SyncFolder(const std::string& /*Folder*/) {}

double AgeS(const std::string& Path)
{
    WIN32_FILE_ATTRIBUTE_DATA Data{};
    if (!::GetFileAttributesExW(Wide(Path).c_str(), GetFileExInfoStandard, &Data) ||
        (Data.dwFileAttributes & (FILE_ATTRIBUTE_DIRECTORY | FILE_ATTRIBUTE_REPARSE_POINT)))
        return -1.0;
    FILETIME Now{};
    ::GetSystemTimeAsFileTime(&Now);
    const auto Ticks = [](const FILETIME& T) {
        return (static_cast<unsigned long long>(T.dwHighDateTime) << 32) | T.dwLowDateTime;
    };
    return (static_cast<double>(Ticks(Now)) - static_cast<double>(Ticks(Data.ftLastWriteTime))) * 1e-7; // 100 ns
}
} // namespace Acres::PlatformFile
#endif
