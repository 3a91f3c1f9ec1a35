// CoreMinimal.h (stand-in): declarations of the Unreal Engine 5 core types the Acres pawn uses, with their UE names
// and signatures, and no behaviour: nothing here is defined, so nothing built against these files can run or link.
// CI compiles the pawn against them (CMake target AcresPawnSyntax) so that a change of the core's API that breaks the
// pawn fails the build. Tools/EngineDeclarations/README.md says how they are kept.
#pragma once

#include <cstddef>
#include <cstdint>

using int32 = std::int32_t;
using uint32 = std::uint32_t;
using int64 = std::int64_t;
using uint64 = std::uint64_t;
using uint8 = std::uint8_t;
using TCHAR = char16_t; // UE on Linux and Mac: UTF-16 code units
#define TEXT(x) u##x
inline constexpr int32 INDEX_NONE = -1;

// Reflection macros: UnrealHeaderTool reads them; the compiler sees nothing.
#define UCLASS(...)
#define USTRUCT(...)
#define UPROPERTY(...)
#define UFUNCTION(...)
#define GENERATED_BODY() ACRES_GENERATED_BODY_STANDIN

class FString
{
public:
    FString();
    FString(const TCHAR* Text);
    FString(const FString& Other);
    FString& operator=(const FString& Other);
    ~FString();
    const TCHAR* operator*() const;
    bool IsEmpty() const;
    friend FString operator/(const FString& Left, const FString& Right);
};

// The UTF-8 conversions (StringConv.h): temporaries whose pointer lives to the end of the full expression.
const TCHAR* StandInUtf8ToTchar(const char* Utf8);
const char* StandInTcharToUtf8(const TCHAR* Text);
#define UTF8_TO_TCHAR(x) StandInUtf8ToTchar(x)
#define TCHAR_TO_UTF8(x) StandInTcharToUtf8(x)

enum EName { NAME_None };
class FName
{
public:
    FName();
    FName(const TCHAR* Name);
    FName(EName Name);
};

template <typename T>
class TOptional
{
public:
    TOptional();
    TOptional(const T& Value);
    TOptional& operator=(const T& Value);
    explicit operator bool() const;
    const T& operator*() const;
    void Reset();
};

struct FVector
{
    double X, Y, Z;
    FVector();
    FVector(double InX, double InY, double InZ);
    FVector operator+(const FVector& V) const;
    FVector operator-(const FVector& V) const;
    static FVector CrossProduct(const FVector& A, const FVector& B);
    static const FVector ZeroVector;
};

struct FRotator
{
    double Pitch, Yaw, Roll; ///< [deg] nose up, clockwise from above, right side down
};

struct FQuat
{
    double X, Y, Z, W;
    FQuat();
    FVector RotateVector(const FVector& V) const;
    FRotator Rotator() const;
};

struct FTransform
{
    FTransform();
    FVector InverseTransformPosition(const FVector& V) const;
};

struct FColor
{
    uint8 B, G, R, A;
    static const FColor White;
    static const FColor Red;
};

struct FMath
{
    template <typename T>
    static T Clamp(const T X, const T Min, const T Max);
    template <typename T>
    static T Min(const T A, const T B);
    template <typename T>
    static T Max(const T A, const T B);
    template <typename T>
    static auto DegreesToRadians(T const& Degrees) -> decltype(Degrees * 1.0);
};

// Logging (Logging/LogMacros.h).
namespace ELogVerbosity
{
enum Type : uint8 { NoLogging, Fatal, Error, Warning, Display, Log, Verbose, VeryVerbose, All };
}
struct FLogCategoryStandIn
{
    FLogCategoryStandIn(const TCHAR* Name, ELogVerbosity::Type Default, ELogVerbosity::Type Compile);
};
template <typename... Args>
void StandInLog(const FLogCategoryStandIn& Category, ELogVerbosity::Type Verbosity, const TCHAR* Format, Args... Values);
#define DEFINE_LOG_CATEGORY_STATIC(Name, Default, Compile)                                                           \
    static FLogCategoryStandIn Name(TEXT(#Name), ELogVerbosity::Default, ELogVerbosity::Compile)
#define UE_LOG(Category, Verbosity, Format, ...) StandInLog(Category, ELogVerbosity::Verbosity, Format __VA_OPT__(, ) __VA_ARGS__)

// UObject (UObject/Object.h) and UClass (UObject/Class.h).
class UClass;
class UObject
{
public:
    virtual ~UObject();
    uint32 GetUniqueID() const;
    template <class TReturnType>
    TReturnType* CreateDefaultSubobject(FName SubobjectName, bool bTransient = false);
};
