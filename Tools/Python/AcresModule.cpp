// The Python module acres: the model from Python, numpy, pandas and notebooks, with the CLI's options as keyword
// arguments (dashes as underscores) and the CLI's answers: soil_state (soil-state --json), tyre (tyre --json),
// drawbar (the drawbar CSV), sweep (the sweep CSV). The computations are the tools' own (SoilLibraryFile.h,
// TyreRun.h, DrawbarRun.h, SweepGrid.h); this file only converts. Bad arguments raise ValueError with the CLI's
// message.
#include "Commands/Commands.h"
#include "DrawbarRun.h"
#include "OptionChecks.h"
#include "SoilLibraryFile.h"
#include "SweepGrid.h"
#include "ToolConfig.h"
#include "TyreRun.h"

#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <sstream>

namespace py = pybind11;
using namespace pybind11::literals;
using namespace Acres;

namespace
{
[[noreturn]] void Fail(const std::string& Message) { throw py::value_error(Message); }
using Cli::ShortText;

py::object FromJson(const nlohmann::json& J)
{
    if (J.is_object())
    {
        py::dict D;
        for (const auto& [Key, Value] : J.items())
            D[py::str(Key)] = FromJson(Value);
        return D;
    }
    if (J.is_array())
    {
        py::list L;
        for (const auto& V : J)
            L.append(FromJson(V));
        return L;
    }
    if (J.is_string())
        return py::str(J.get<std::string>());
    if (J.is_boolean())
        return py::bool_(J.get<bool>());
    if (J.is_number_integer())
        return py::int_(J.get<long long>());
    if (J.is_number())
        return py::float_(J.get<double>());
    return py::none();
}

/// The most items of a list keyword (the CLI's ranges hold at most 100,001 values).
constexpr size_t MaxListItems = 100001;

[[noreturn]] void TypeFail(const std::string& Message) { throw py::type_error(Message); }

std::string TypeName(const py::handle& V) { return py::str(py::type::handle_of(V).attr("__name__")).cast<std::string>(); }

/// A string keyword: a str without NUL (a path would be cut there), else TypeError or ValueError naming it.
std::string TextKeyword(const py::handle& V, const std::string& Name)
{
    if (!py::isinstance<py::str>(V))
        TypeFail(fmt::format("{}: a string, not {}", Name, TypeName(V)));
    std::string S = V.cast<std::string>();
    if (S.find('\0') != std::string::npos)
        Fail(fmt::format("{}: a NUL character in the string (refused: a path or a name would be cut there)", Name));
    return S;
}

/// A whole-number keyword in Min .. Max: an int (or an object with __index__, such as a numpy integer), never a
/// bool or a float (2.7 and 1e300 are no gear); else TypeError or ValueError naming it.
long long IntegerKeyword(const py::handle& V, const std::string& Name, long long Min, long long Max)
{
    if (py::isinstance<py::bool_>(V) || py::isinstance<py::float_>(V) || !py::hasattr(V, "__index__"))
        TypeFail(fmt::format("{}: an integer, not {}", Name, TypeName(V)));
    const py::object Index = py::reinterpret_steal<py::object>(PyNumber_Index(V.ptr()));
    if (!Index)
        throw py::error_already_set();
    int Overflow = 0;
    const long long I = PyLong_AsLongLongAndOverflow(Index.ptr(), &Overflow);
    if (Overflow != 0 || I < Min || I > Max)
        Fail(fmt::format("{} = {}: must be an integer in {} .. {}", Name,
                         ShortText(py::str(Index).cast<std::string>()), Min, Max));
    return I;
}

/// A boolean keyword: True or False only.
bool BoolKeyword(const py::handle& V, const std::string& Name)
{
    if (!py::isinstance<py::bool_>(V))
        TypeFail(fmt::format("{}: True or False, not {}", Name, TypeName(V)));
    return V.cast<bool>();
}

/// A number keyword: an int or a float (or a numpy scalar), finite; else TypeError or ValueError naming it.
double NumberKeyword(const py::handle& V, const std::string& Name)
{
    if (py::isinstance<py::bool_>(V) || py::isinstance<py::str>(V) || !py::hasattr(V, "__float__"))
        TypeFail(fmt::format("{}: a number, not {}", Name, TypeName(V)));
    const py::object F = py::reinterpret_steal<py::object>(PyNumber_Float(V.ptr()));
    if (!F)
        throw py::error_already_set();
    const double D = PyFloat_AsDouble(F.ptr());
    if (!std::isfinite(D))
        Fail(fmt::format("{} = {}: must be a finite number", Name, D > 0 ? "inf" : D < 0 ? "-inf" : "nan"));
    return D;
}

/// A keyword value as the CLI's option text: a number, a string, or a flat list or tuple of them (joined with
/// commas; at most MaxListItems, not nested, so a list that holds itself cannot recurse); numbers as the CSVs
/// write them. TypeError or ValueError naming the keyword.
std::string OptionText(const py::handle& V, const std::string& Name, bool bInList = false)
{
    if (py::isinstance<py::str>(V))
        return TextKeyword(V, Name);
    if (py::isinstance<py::bool_>(V))
        TypeFail(fmt::format("{}: a number, a string or a list, not a bool", Name));
    if (py::isinstance<py::int_>(V))
    {
        int Overflow = 0;
        const long long I = PyLong_AsLongLongAndOverflow(V.ptr(), &Overflow);
        if (Overflow != 0)
            Fail(fmt::format("{}: an integer beyond 64 bits", Name));
        return fmt::format("{}", I);
    }
    if (py::isinstance<py::float_>(V))
        return Tools::CsvNumber(NumberKeyword(V, Name));
    if (py::isinstance<py::list>(V) || py::isinstance<py::tuple>(V))
    {
        if (bInList)
            TypeFail(fmt::format("{}: a flat list of numbers or strings, not a list inside a list", Name));
        const py::sequence Items = V.cast<py::sequence>();
        if (Items.size() > MaxListItems)
            Fail(fmt::format("{}: {} items; at most {} (use FROM:TO:STEP for a long range)", Name, Items.size(),
                             MaxListItems));
        std::string S;
        for (size_t I = 0; I < Items.size(); ++I)
        {
            if (I % 4096 == 0 && PyErr_CheckSignals() != 0) // Ctrl-C: KeyboardInterrupt
                throw py::error_already_set();
            const py::object Item = Items[I];
            S += (I ? "," : "") + OptionText(Item, Name, true);
        }
        return S;
    }
    if (py::hasattr(V, "__float__")) // numpy scalars
        return Tools::CsvNumber(NumberKeyword(V, Name));
    TypeFail(fmt::format("{}: a number, a string or a list of them, not {}", Name, TypeName(V)));
}

/// A progress callback for the long loops run without the GIL: it takes the GIL and turns a pending Ctrl-C into
/// KeyboardInterrupt (thrown through the loop, which stops).
void CheckSignals()
{
    py::gil_scoped_acquire Gil;
    if (PyErr_CheckSignals() != 0)
        throw py::error_already_set();
}

std::string OptionName(std::string Key)
{
    if (Key == "cls")
        return "class";
    std::replace(Key.begin(), Key.end(), '_', '-');
    return Key;
}

/// Runs F with the tools' exceptions as ValueError (bad input, a bad config file).
template <typename F> auto Checked(F&& Body)
{
    try
    {
        return Body();
    }
    catch (const Tools::FConfigError& E)
    {
        throw py::value_error(E.what());
    }
    catch (const Tools::FDrawbarInputError& E)
    {
        throw py::value_error(E.what());
    }
    catch (const Tools::FTyreInputError& E)
    {
        throw py::value_error(E.what());
    }
    catch (const Cli::FUsageError& E)
    {
        throw py::value_error(E.what());
    }
    catch (const py::cast_error& E) // a backstop: every keyword is converted explicitly above
    {
        throw py::type_error(std::string("a keyword of the wrong type: ") + E.what());
    }
}

/// CSV text (header, then rows; '#' lines skipped) into columns: a column of numbers (or empty fields, NaN) is a
/// numpy float64 array, read back bit for bit (the CSV numbers are the shortest round-trip text); any other a
/// list of str. A pandas DataFrame when pandas is there, else a dict of numpy arrays.
py::object Table(const std::string& Csv)
{
    std::stringstream In(Csv);
    std::string Line;
    std::vector<std::string> Header;
    std::vector<std::vector<std::string>> Columns;
    auto Split = [](const std::string& L) {
        // Fields may be quoted ("a, b" with "" for a quote), as CsvText writes them.
        std::vector<std::string> F(1);
        bool bQuoted = false;
        for (size_t I = 0; I < L.size(); ++I)
        {
            const char C = L[I];
            if (bQuoted && C == '"' && I + 1 < L.size() && L[I + 1] == '"')
                F.back() += '"', ++I;
            else if (C == '"')
                bQuoted = !bQuoted;
            else if (C == ',' && !bQuoted)
                F.emplace_back();
            else
                F.back() += C;
        }
        return F;
    };
    while (std::getline(In, Line))
    {
        if (Line.empty() || Line[0] == '#')
            continue;
        if (Header.empty())
        {
            Header = Split(Line);
            Columns.resize(Header.size());
            continue;
        }
        const std::vector<std::string> F = Split(Line);
        for (size_t I = 0; I < Columns.size(); ++I)
            Columns[I].push_back(I < F.size() ? F[I] : std::string());
    }
    py::module_ Numpy = py::module_::import("numpy");
    py::dict Out;
    for (size_t C = 0; C < Header.size(); ++C)
    {
        std::vector<double> Numbers;
        bool bNumeric = false, bText = false;
        for (const std::string& S : Columns[C])
        {
            if (S.empty())
            {
                Numbers.push_back(std::nan(""));
                continue;
            }
            double V = 0.0;
            const auto [End, Error] = std::from_chars(S.data(), S.data() + S.size(), V);
            if (Error != std::errc() || End != S.data() + S.size())
            {
                bText = true;
                break;
            }
            bNumeric = true;
            Numbers.push_back(V);
        }
        if (bNumeric && !bText)
            Out[py::str(Header[C])] = Numpy.attr("array")(py::cast(Numbers), "dtype"_a = "float64");
        else
            Out[py::str(Header[C])] = Numpy.attr("array")(py::cast(Columns[C]), "dtype"_a = "object");
    }
    try
    {
        py::module_ Pandas = py::module_::import("pandas");
        return Pandas.attr("DataFrame")(Out);
    }
    catch (const py::error_already_set& E)
    {
        if (!E.matches(PyExc_ImportError))
            throw;
        return Out;
    }
}

std::map<std::string, std::string> SweepOptions(const py::kwargs& Keywords, std::string& Shard, int& Jobs)
{
    std::map<std::string, std::string> O;
    for (const auto& [Key, Value] : Keywords)
    {
        const std::string K = Key.cast<std::string>();
        if (Value.is_none())
            continue;
        if (K == "shard")
        {
            if (py::isinstance<py::tuple>(Value) || py::isinstance<py::list>(Value))
            {
                const py::sequence T = Value.cast<py::sequence>();
                if (T.size() != 2)
                    Fail("shard: (I, N) with 0 <= I < N");
                const long long N = IntegerKeyword(T[1], "shard (N)", 1, 100000);
                Shard = fmt::format("{}/{}", IntegerKeyword(T[0], "shard (I)", 0, N - 1), N);
            }
            else
                Shard = TextKeyword(Value, "shard");
            continue;
        }
        if (K == "jobs")
        {
            Jobs = static_cast<int>(IntegerKeyword(Value, "jobs", 1, 256));
            continue;
        }
        O[OptionName(K)] = OptionText(Value, OptionName(K));
    }
    return O;
}

Tools::FDrawbarRequest DrawbarRequest(const py::kwargs& Keywords, std::vector<double>& Inputs)
{
    Tools::FDrawbarRequest Q;
    std::string Slips = "0.05:0.30:0.05", Pulls = "0.1:0.8:0.05";
    bool bSlips = false, bPulls = false;
    for (const auto& [Key, Value] : Keywords)
    {
        const std::string K = Key.cast<std::string>();
        if (Value.is_none())
            continue;
        auto Number = [&] {
            const std::vector<double> V = Tools::ParseNumberList(OptionText(Value, OptionName(K)), "--" + OptionName(K));
            if (V.size() != 1)
                Fail(fmt::format("--{}: one number", OptionName(K)));
            return V[0];
        };
        if (K == "vehicle") Q.Vehicle = TextKeyword(Value, K);
        else if (K == "config") Q.ConfigPath = TextKeyword(Value, K);
        else if (K == "surface") Q.Surface = TextKeyword(Value, K);
        else if (K == "cls") Q.ClassId = TextKeyword(Value, K);
        else if (K == "condition") Q.Condition = TextKeyword(Value, K);
        else if (K == "theta") Q.Theta = Number();
        else if (K == "density_mg_m3" || K == "density") Q.DensityMgM3 = Number();
        else if (K == "wetness") Q.Wetness = Number();
        else if (K == "inflation_kpa")
        {
            const std::vector<double> P = Tools::ParseNumberList(OptionText(Value, "inflation-kpa"), "--inflation-kpa");
            if (P.size() > 2)
                Fail("--inflation-kpa: give F or (F, R) [kPa]");
            Q.FrontInflationKpa = P[0];
            Q.RearInflationKpa = P.back();
        }
        else if (K == "ballast_kg") Q.BallastKg = Number();
        else if (K == "axle_loads_n")
        {
            const std::vector<double> L = Tools::ParseNumberList(OptionText(Value, "axle-loads-n"), "--axle-loads-n");
            if (L.size() != 2)
                Fail("--axle-loads-n: give (F, R), the static front and rear axle loads, N");
            Q.FrontAxleLoadN = L[0];
            Q.RearAxleLoadN = L[1];
        }
        else if (K == "speed") Q.SpeedMS = Number();
        else if (K == "slope_pct") Q.SlopePct = Number();
        else if (K == "dt") Q.DtS = Number();
        else if (K == "gear") Q.Gear = static_cast<int>(IntegerKeyword(Value, K, 0, 99));
        else if (K == "stall_slip") Q.StallSlip = Number();
        else if (K == "ruts") Q.bRuts = BoolKeyword(Value, K);
        else if (K == "mode")
        {
            const std::string M = TextKeyword(Value, K);
            if (M != "set-slip" && M != "set-pull")
                Fail(fmt::format("--mode = {}: must be set-slip or set-pull", M));
            Q.Mode = M == "set-slip" ? Tools::EDrawbarMode::SetSlip : Tools::EDrawbarMode::SetPull;
        }
        else if (K == "slips") Slips = OptionText(Value, "slips"), bSlips = true;
        else if (K == "pulls") Pulls = OptionText(Value, "pulls"), bPulls = true;
        else
            Fail(fmt::format("drawbar: unknown keyword '{}'", ShortText(K)));
    }
    if (Q.Mode == Tools::EDrawbarMode::SetSlip && bPulls)
        Fail("--pulls: only with mode='set-pull' (set-slip takes slips)");
    if (Q.Mode == Tools::EDrawbarMode::SetPull && bSlips)
        Fail("--slips: only with mode='set-slip' (set-pull takes pulls)");
    Inputs = Q.Mode == Tools::EDrawbarMode::SetSlip ? Tools::ParseNumberList(Slips, "--slips")
                                                     : Tools::ParseNumberList(Pulls, "--pulls");
    Tools::CheckDrawbarInputs(Q.Mode, Inputs);
    return Q;
}

std::string DrawbarCsvOf(const py::kwargs& Keywords)
{
    return Checked([&] {
        std::vector<double> Inputs;
        const Tools::FDrawbarRequest Q = DrawbarRequest(Keywords, Inputs);
        const Tools::FResolvedDrawbar Run = Tools::ResolveDrawbar(Q);
        std::vector<Bench::FDrawbarPoint> Points;
        {
            py::gil_scoped_release Release;
            Points = Tools::RunDrawbarSeries(Run, Inputs, [](size_t, size_t) { CheckSignals(); });
        }
        return Tools::DrawbarCsv(Run, Points);
    });
}

std::string SweepCsvOf(const py::kwargs& Keywords)
{
    return Checked([&] {
        std::string Shard;
        int Jobs = 1;
        const auto Options = SweepOptions(Keywords, Shard, Jobs);
        const auto [I, N] = Shard.empty() ? std::pair<uint64_t, uint64_t>{0, 1} : Tools::ParseShard(Shard);
        const Tools::FSweepGrid Grid = Tools::BuildSweepGrid(Options);
        std::string Text = Tools::SweepHeader() + "\n";
        {
            py::gil_scoped_release Release;
            Tools::RunSweep(Grid, I, N, Jobs, [&Text](uint64_t, const std::string& Row) { Text += Row + "\n"; },
                            [](const Tools::FSweepProgress&) { CheckSignals(); });
        }
        return Text;
    });
}
} // namespace

PYBIND11_MODULE(acres, M)
{
    using namespace pybind11::literals;
    M.doc() = "Acres terramechanics: the tyre and soil model of the Acres vehicles (the terramechanics tool's "
              "soil-state, tyre, drawbar and sweep, with the options as keyword arguments).";

    M.def(
        "soil_state",
        [](const std::string& Cls, std::optional<double> Theta, std::optional<double> DensityMgM3, double Wetness,
           double RootCohesionPa, std::optional<double> Se) {
            // soil-state --class CLS --theta X [--se S] [--density D] [--wetness W] [--root-cohesion-pa C] --json
            const FSoilClass* C = FindSoilClass(Cls);
            if (!C)
                Fail(fmt::format("unknown soil class '{}'; valid classes: {}", Cls, SoilClassIdList()));
            return Checked([&] {
                Cli::FSoilClamps Clamps;
                nlohmann::json J = Tools::SoilStateJson(
                    Cli::CheckedSoilState(*C, Theta, Se, DensityMgM3, Wetness, RootCohesionPa, &Clamps));
                J["se_clamped"] = Clamps.bSe; // as soil-state --json
                J["density_clamped"] = Clamps.bDensity;
                return FromJson(J);
            });
        },
        "cls"_a, "theta"_a = py::none(), "density_mg_m3"_a = py::none(), "wetness"_a = 0.0,
        "root_cohesion_pa"_a = 0.0, "se"_a = py::none(),
        "One soil state in SI: the keys and values of `terramechanics soil-state --json`.");

    M.def(
        "tyre",
        [](const std::string& Cls, std::optional<double> Theta, std::optional<double> LoadN, const py::kwargs& K) {
            return Checked([&] {
                Tools::FTyreRequest Q;
                Q.ClassId = Cls;
                Q.Theta = Theta;
                Q.LoadN = LoadN;
                for (const auto& [Key, Value] : K)
                {
                    const std::string Name = Key.cast<std::string>();
                    if (Value.is_none())
                        continue;
                    if (Name == "vehicle") Q.Vehicle = TextKeyword(Value, Name);
                    else if (Name == "axle") Q.Axle = TextKeyword(Value, Name);
                    else if (Name == "config") Q.ConfigPath = TextKeyword(Value, Name);
                    else if (!Tools::SetTyreOption(Q, Name, NumberKeyword(Value, Name)))
                        Fail(fmt::format("tyre: unknown keyword '{}'", ShortText(Name)));
                }
                return FromJson(Tools::TyreJson(Q));
            });
        },
        "cls"_a, "theta"_a = py::none(), "load_n"_a = py::none(),
        "One tyre on a soil state: the keys of `terramechanics tyre --json`. Keywords as the options: vehicle, axle, "
        "density_mg_m3, radius_m, width_m, inflation_kpa, carcass_kpa, aspect_ratio, lug_height_m, lug_area_ratio, "
        "tread_k_m, hysteresis, max_sinkage_m, rut_m, slip_lag, wetness, root_cohesion_pa, config.");

    M.def(
        "drawbar_csv", [](const py::kwargs& K) { return DrawbarCsvOf(K); },
        "The drawbar test: the text of `terramechanics drawbar --csv`, byte for byte. Keywords as the options: "
        "vehicle, config, surface, cls, condition, theta, density_mg_m3, wetness, inflation_kpa (F or (F, R)), "
        "ballast_kg, axle_loads_n ((F, R)), mode ('set-slip' or 'set-pull'), slips, pulls, gear, stall_slip, "
        "slope_pct, speed, dt, ruts. Without the CLI's '#' lines; every row has held, steady and not_held.");
    M.def(
        "drawbar", [](const py::kwargs& K) { return Table(DrawbarCsvOf(K)); },
        "The drawbar test as a table (pandas DataFrame, or a dict of numpy arrays without pandas): the columns of "
        "the drawbar CSV. Keywords as drawbar_csv.");
    M.def(
        "sweep_csv", [](const py::kwargs& K) { return SweepCsvOf(K); },
        "A sweep: the header and rows of `terramechanics sweep` (without its '#' lines). Keywords as the sweep's "
        "options (lists or 'A,B', 'FROM:TO:STEP'; cls for --class), shard=(I, N), jobs=N.");
    M.def(
        "sweep", [](const py::kwargs& K) { return Table(SweepCsvOf(K)); },
        "A sweep as a table (pandas DataFrame, or a dict of numpy arrays without pandas): one row per point, the "
        "inputs then the outputs. Keywords as sweep_csv.");
    M.def(
        "sweep_points",
        [](const py::kwargs& K) {
            return Checked([&] {
                std::string Shard;
                int Jobs = 1;
                return Tools::BuildSweepGrid(SweepOptions(K, Shard, Jobs)).PointCount();
            });
        },
        "The number of points of a sweep's grid (to split it into shards).");
}
