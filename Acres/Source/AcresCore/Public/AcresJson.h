// AcresJson.h: the strict JSON reading of every Acres file (configurations, map files, the soil library), for any
// nlohmann basic_json type (the header needs no JSON include; the caller has one):
//   - nesting deeper than MaxJsonDepth is refused while parsing (the parser callback sees the depth), so that no
//     later recursion (type checks, dump) can overflow the stack;
//   - a key twice in one object is refused (nlohmann keeps the last one silently);
//   - anything after the value (garbage, a NUL) is refused;
//   - messages quote a value by ShortJson, never in full.
#pragma once

#include <cstddef>
#include <set>
#include <string>
#include <string_view>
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
    return true;
}
} // namespace Acres
