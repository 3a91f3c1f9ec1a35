// AcresJson.h: the strict JSON reading of every Acres file (configurations, map files, the soil library), for any
// nlohmann basic_json type (the header needs no JSON include; the caller has one):
//   - nesting deeper than MaxJsonDepth is refused while parsing (the parser callback sees the depth), so that no
//     later recursion (type checks, dump) can overflow the stack;
//   - a key twice in one object is refused (nlohmann keeps the last one silently);
//   - anything after the value (garbage, a NUL) is refused;
//   - a number that is not zero but reads as 0 (1e-400: below the smallest double) is refused, so that no value
//     turns into the "0: none" of a key by underflow;
//   - messages quote a value by ShortJson, never in full.
#pragma once

#include <charconv>
#include <cstddef>
#include <optional>
#include <algorithm>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace Acres
{
/// Objects and arrays nest at most this deep in an Acres file (the deepest shipped file nests 5).
inline constexpr int MaxJsonDepth = 32;
/// An object holds at most this many keys (the largest shipped object holds 40; 64 surface templates at most).
inline constexpr size_t MaxJsonObjectKeys = 1024;
/// A quoted value in a message is cut to this many characters.
inline constexpr size_t ShortJsonChars = 40;

/// A value for a message: scalars and short flat lists as JSON cut to ShortJsonChars, others by their size only.
template <typename JsonT>
std::string ShortJson(const JsonT& V)
{
    if (V.is_object())
        return "an object of " + std::to_string(V.size()) + " keys";
    if (V.is_array())
    {
        // A short list of scalars is shown (no recursion: its elements are scalars), any other by its size.
        bool bFlat = V.size() <= 4;
        for (const auto& E : V)
            bFlat = bFlat && !E.is_structured();
        if (!bFlat)
            return "a list of " + std::to_string(V.size());
    }
    std::string Text = V.dump(-1, ' ', false, JsonT::error_handler_t::replace);
    if (Text.size() > ShortJsonChars)
        Text = Text.substr(0, ShortJsonChars - 3) + "...";
    return Text;
}

/// True when Token (a number as written) is not zero but reads as 0: below the smallest double (1e-400). The
/// parse is locale-free (std::from_chars).
inline bool ReadsAsZeroButIsNot(std::string_view Token)
{
    const size_t Exponent = Token.find_first_of("eE");
    bool bNonZeroDigit = false;
    for (size_t I = 0; I < std::min(Exponent, Token.size()); ++I)
        bNonZeroDigit = bNonZeroDigit || (Token[I] >= '1' && Token[I] <= '9');
    if (!bNonZeroDigit)
        return false;
    double V = 1.0;
    const auto [Ptr, Ec] = std::from_chars(Token.data(), Token.data() + Token.size(), V);
    (void)Ptr;
    if (Ec == std::errc())
        return V == 0.0;
    if (Ec != std::errc::result_out_of_range)
        return false;
    // Out of range: an underflow has a negative exponent, or (without one) only zeros before the point.
    if (Exponent != std::string_view::npos)
        return Exponent + 1 < Token.size() && Token[Exponent + 1] == '-';
    const std::string_view Digits = Token.substr(Token[0] == '-' ? 1 : 0);
    return Digits.size() > 1 && Digits[0] == '0' && Digits[1] == '.';
}

/// The first number of a JSON text that is not zero but reads as 0 (underflow), as written, with its offset.
inline std::optional<std::pair<std::string, size_t>> FirstUnderflowingNumber(std::string_view Text)
{
    bool bString = false;
    for (size_t I = 0; I < Text.size(); ++I)
    {
        const char C = Text[I];
        if (bString)
        {
            if (C == '\\')
                ++I;
            else if (C == '"')
                bString = false;
            continue;
        }
        if (C == '"')
        {
            bString = true;
            continue;
        }
        if (C != '-' && (C < '0' || C > '9'))
            continue;
        size_t End = I;
        while (End < Text.size() && (std::string_view("0123456789+-.eE").find(Text[End]) != std::string_view::npos))
            ++End;
        if (ReadsAsZeroButIsNot(Text.substr(I, End - I)))
            return std::make_pair(std::string(Text.substr(I, std::min<size_t>(End - I, ShortJsonChars))), I);
        I = End - 1;
    }
    return std::nullopt;
}

/// Parses Text into Out by the rules above. False with "FILE: REASON" in Error.
template <typename JsonT>
bool ParseJsonStrict(std::string_view Text, const std::string& FileName, JsonT& Out, std::string& Error)
{
    // nlohmann's lexer takes a NUL byte for the end of the input: "{...}\0garbage" would pass as strict.
    if (const size_t Nul = Text.find('\0'); Nul != std::string_view::npos)
    {
        Error = FileName + ": not valid JSON: a NUL byte at offset " + std::to_string(Nul) + " (refused)";
        return false;
    }
    std::vector<std::set<std::string>> Keys; // the keys seen in each open object
    std::string Problem;
    auto Callback = [&](int Depth, typename JsonT::parse_event_t Event, JsonT& Parsed) -> bool {
        using E = typename JsonT::parse_event_t;
        if (!Problem.empty())
            return false;
        if (Event == E::object_start || Event == E::array_start)
        {
            if (Depth >= MaxJsonDepth)
            {
                Problem = "nested deeper than " + std::to_string(MaxJsonDepth) + " levels (refused)";
                return false;
            }
            if (Event == E::object_start)
                Keys.emplace_back();
        }
        else if (Event == E::object_end && !Keys.empty())
            Keys.pop_back();
        else if (Event == E::key && !Keys.empty())
        {
            const std::string Key = Parsed.template get<std::string>();
            if (Keys.back().size() >= MaxJsonObjectKeys) // an ordered_json object inserts in linear time
            {
                Problem = "an object with more than " + std::to_string(MaxJsonObjectKeys) + " keys (refused)";
                return false;
            }
            if (!Keys.back().insert(Key).second)
            {
                std::string Shown = Key.size() > ShortJsonChars ? Key.substr(0, ShortJsonChars) + "..." : Key;
                Problem = "the key \"" + Shown + "\" appears twice in one object (refused: which one would count?)";
                return false;
            }
        }
        return true;
    };
    try
    {
        // Strict: the whole text must be one value (trailing bytes, a NUL included, are an error); no comments.
        Out = JsonT::parse(Text.begin(), Text.end(), Callback, true, false);
    }
    catch (const typename JsonT::exception& Ex) // parse errors, and numbers out of range
    {
        Error = FileName + ": not valid JSON: " + (Problem.empty() ? std::string(Ex.what()) : Problem);
        return false;
    }
    if (!Problem.empty() || Out.is_discarded())
    {
        Error = FileName + ": not valid JSON: " + (Problem.empty() ? std::string("refused") : Problem);
        return false;
    }
    if (const auto Tiny = FirstUnderflowingNumber(Text))
    {
        Error = FileName + ": the number " + Tiny->first + " at offset " + std::to_string(Tiny->second) +
                " is not zero but reads as 0 (below the smallest double, 4.9e-324): refused (write 0 for zero)";
        return false;
    }
    return true;
}
} // namespace Acres
