"""The Python module acres (issue 16): the worked example and an Example States row from Python, the CLI's answers
(soil-state --json, tyre --json, the drawbar and sweep CSVs) bit for bit, the CLI's messages as ValueError, and a
sweep mapped over a dask.distributed LocalCluster."""
import io
import json
import os
import subprocess
import tempfile

import numpy
import pandas
import pytest

import acres
from conftest import BUILD, ROOT

TOOL = os.path.join(BUILD, "Tools", "Terramechanics", "terramechanics")


def printed(digits):
    """The tolerance of a figure printed with that many decimals: half a unit of its last digit."""
    return 0.5 * 10.0 ** -digits + 1e-12


def cli(*args, check=True):
    run = subprocess.run([TOOL, *args], capture_output=True, text=True, cwd=ROOT)
    if check:
        assert run.returncode == 0, run.stderr
    return run


def cli_error(*args):
    """The CLI's message for bad input (exit status 2), without its 'terramechanics: ' prefix."""
    run = cli(*args, check=False)
    assert run.returncode == 2, run.stdout + run.stderr
    line = run.stderr.strip().splitlines()[-1]
    assert line.startswith("terramechanics: ")
    return line[len("terramechanics: "):]


# ---- The spec's Worked Example (field F21: silt loam at theta 0.2242, firm) ---------------------------------------

def test_worked_example_soil():
    s = acres.soil_state("silt_loam", 0.2242)
    assert abs(s["se"] - 0.433) <= printed(3)
    assert abs(s["suction_pa"] / 1e3 - 36.3) <= printed(1)
    assert abs(s["suction_stress_pa"] / 1e3 - 15.7) <= printed(1)
    assert abs(s["cohesion_pa"] / 1e3 - 16.2) <= printed(1)
    assert abs(s["friction_deg"] - 33.0) <= printed(1)
    assert abs(s["bearing_ratio"] - 1.27) <= printed(2)
    assert abs(s["kc"] / 1e3 - 25.4) <= printed(1)
    assert abs(s["kphi"] / 1e3 - 5086) <= printed(0)
    assert abs(s["cone_index_pa"] / 1e6 - 2.26) <= printed(2)


def test_worked_example_rear_tyre():
    t = acres.tyre("silt_loam", 0.2242, 17120, vehicle="maxxum", axle="rear")
    assert abs(t["rigid_pressure_pa"] / 1e3 - 186) <= printed(0)
    assert t["mode"] == 1  # flexible
    assert abs(t["sinkage_m"] * 100 - 1.08) <= printed(2)
    assert abs(t["flat_length_m"] - 0.263) <= printed(3)
    assert abs(t["deflection_m"] * 100 - 0.96) <= printed(2)
    assert abs(t["contact_length_m"] - 0.323) <= printed(3)
    assert abs(t["contact_area_m2"] - 0.210) <= printed(3)
    assert abs(t["pressure_pa"] / 1e3 - 81.5) <= printed(1)
    assert abs(t["compaction_resistance_n"] - 377) <= printed(0)
    assert abs(t["shear_capacity_n"] / 1e3 - 15.6) <= printed(1)
    assert abs(t["grip_ratio"] - 0.91) <= printed(2)
    # F_s / N at 5, 10, 15, 20 % (clarification 8: 0.505 at 10 %, +- 0.001).
    ratios = t["traction_ratios"]
    assert abs(ratios[0] - 0.30) <= printed(2)
    assert abs(ratios[1] - 0.505) <= 0.001
    assert abs(ratios[2] - 0.64) <= printed(2)
    assert abs(ratios[3] - 0.73) <= printed(2)
    # Brixius: B_n about 119, NT/W 0.265 / 0.451 / 0.579 / 0.666.
    assert abs(t["brixius_mobility_number"] - 119) <= printed(0)
    for got, want in zip(t["brixius_net_traction_ratios"], [0.265, 0.451, 0.579, 0.666]):
        assert abs(got - want) <= printed(3)


def test_example_states_row():
    # Spec, "Example States": silt loam at 1.45 Mg/m^3, S_e 0.5: theta 0.249, c 14.1 kPa, phi 33.0, k_c 22.8,
    # k_phi 4555, CI 1.73 MPa, mu_r 0.90.
    s = acres.soil_state("silt_loam", se=0.5, density_mg_m3=1.45)
    assert abs(s["theta"] - 0.249) <= printed(3)
    assert abs(s["cohesion_pa"] / 1e3 - 14.1) <= printed(1)
    assert abs(s["friction_deg"] - 33.0) <= printed(1)
    assert abs(s["kc"] / 1e3 - 22.8) <= printed(1)
    assert abs(s["kphi"] / 1e3 - 4555) <= printed(0)
    assert abs(s["cone_index_pa"] / 1e6 - 1.73) <= printed(2)
    assert abs(s["rubber_friction"] - 0.90) <= printed(2)


# ---- The CLI's answers, bit for bit --------------------------------------------------------------------------------

def test_soil_state_equals_the_cli_json():
    cli_json = json.loads(cli("soil-state", "--class", "clay", "--theta", "0.31", "--density", "1.3",
                              "--wetness", "0.4", "--root-cohesion-pa", "2000", "--json").stdout)
    assert acres.soil_state("clay", 0.31, density_mg_m3=1.3, wetness=0.4, root_cohesion_pa=2000) == cli_json


def test_tyre_equals_the_cli_json():
    cli_json = json.loads(cli("tyre", "--class", "loam", "--theta", "0.25", "--load-n", "9000", "--radius-m", "0.8",
                              "--width-m", "0.5", "--inflation-kpa", "120", "--rut-m", "0.02", "--json").stdout)
    assert acres.tyre("loam", 0.25, 9000, radius_m=0.8, width_m=0.5, inflation_kpa=120, rut_m=0.02) == cli_json


def test_drawbar_equals_the_cli_csv_bit_for_bit():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "d.csv")
        cli("drawbar", "--class", "clay", "--condition", "wet", "--inflation-kpa", "60,120", "--slips", "0.1,0.25",
            "--no-plot", "--csv", path)
        with open(path) as f:
            lines = f.readlines()
    # The CLI's CSV starts with its '#' lines (version, commit, command); the rows are the module's, byte for byte.
    assert [line.split(":")[0] for line in lines[:3]] == ["# version", "# git commit", "# command"]
    assert lines[2].startswith("# command: terramechanics drawbar --class clay")
    text = "".join(line for line in lines if not line.startswith("#"))
    keywords = dict(cls="clay", condition="wet", inflation_kpa=(60, 120), slips=[0.1, 0.25])
    assert acres.drawbar_csv(**keywords) == text
    frame = acres.drawbar(**keywords)
    assert isinstance(frame, pandas.DataFrame)
    rows = [line.split(",") for line in text.splitlines()]
    header = rows[0]
    for name in ("pull_n", "net_traction_ratio", "tractive_efficiency", "rear_sinkage_m", "front_slip"):
        column = header.index(name)
        # float() of the CSV text is correctly rounded: equal floats are the same bits.
        assert frame[name].tolist() == [float(r[column]) for r in rows[1:]], name
    assert frame["ground"].tolist() == ["clay wet", "clay wet"]
    assert frame["config_file"].tolist() == ["Content/Simulation/tractor.json"] * 2
    assert frame["steady"].tolist() == [1.0, 1.0] and frame["held"].tolist() == [1.0, 1.0]
    assert len(set(header)) == len(header), "a column appears twice"


def test_the_records_name_the_config_file_read():
    # A Polaris file of another name in another folder is the file named (not a polaris.json beside it).
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "pol2.json")
        with open(os.path.join(ROOT, "Content/Simulation/polaris.json")) as src, open(path, "w") as dst:
            dst.write(src.read())
        frame = acres.drawbar(vehicle="polaris", config=path, slips=[0.1])
        assert frame["config_file"].tolist() == [path]
        assert acres.tyre("loam", 0.25, 3000, vehicle="polaris", config=path)["config_file"] == path
    assert acres.tyre("loam", 0.25, 3000, vehicle="polaris")["config_file"] == "Content/Simulation/polaris.json"
    assert acres.tyre("loam", 0.25, 9000, radius_m=0.8, width_m=0.5, inflation_kpa=120)["config_file"] == ""


def test_set_pull_rows_carry_held_steady_and_the_reason():
    # The Polaris on firm loam at 3 m/s: the CVT holds the speed up to a pull; the first pull it does not hold
    # (below half the asked speed, or a slip above the stall limit) is the last row, with its reason.
    frame = acres.drawbar(vehicle="polaris", mode="set-pull", pulls="0.3,0.6,0.9", speed=3)
    held = frame["held"].tolist()
    assert held[-1] == 0.0 and all(h == 1.0 for h in held[:-1])
    assert frame["not_held"].tolist()[-1] != ""
    for h, v, s in zip(held, frame["speed_result_m_s"].tolist(), frame["rear_slip"].tolist()):
        if h == 1.0:
            assert v >= 1.5 and s <= 0.3
    with pytest.raises(ValueError) as e:
        acres.drawbar(stall_slip=0.2, slips=[0.1])
    assert "--stall-slip without --mode set-pull" in str(e.value)


def test_sweep_equals_the_cli_csv():
    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "s.csv")
        cli("sweep", "--class", "loam,clay", "--inflation-kpa", "80,160", "--slips", "0.1,0.2", "--quiet",
            "--csv", path)
        with open(path) as f:
            text = "".join(line for line in f if not line.startswith("#"))
    assert acres.sweep_csv(cls=["loam", "clay"], inflation_kpa=[80, 160], slips="0.1,0.2") == text
    frame = acres.sweep(cls=["loam", "clay"], inflation_kpa=[80, 160], slips="0.1,0.2")
    assert len(frame) == 8 == acres.sweep_points(cls=["loam", "clay"], inflation_kpa=[80, 160], slips="0.1,0.2")
    expected = pandas.read_csv(io.StringIO(text), float_precision="round_trip")
    assert frame["net_traction_ratio"].tolist() == expected["net_traction_ratio"].tolist()
    assert frame["point"].tolist() == list(range(8))
    # numpy arrays of float64 for the numbers, text for the names
    assert frame["pull_n"].dtype == numpy.float64
    assert frame["class"].tolist()[:4] == ["loam"] * 4


# ---- Bad input: ValueError with the CLI's message -----------------------------------------------------------------

def test_bad_arguments_raise_value_error_with_the_cli_message():
    with pytest.raises(ValueError) as e:
        acres.soil_state("peat", 0.2)
    assert str(e.value) == cli_error("soil-state", "--class", "peat", "--theta", "0.2")
    with pytest.raises(ValueError) as e:
        acres.soil_state("loam", 0.2, wetness=3)
    assert str(e.value) == cli_error("soil-state", "--class", "loam", "--theta", "0.2", "--wetness", "3")
    with pytest.raises(ValueError) as e:  # above 1: no water content (issue 23: only this is refused)
        acres.soil_state("loam", 1.5)
    assert str(e.value) == cli_error("soil-state", "--class", "loam", "--theta", "1.5")
    # above theta_s(rho): the spec clamps S_e to 1 and says so (issue 23)
    wet = acres.soil_state("loam", 0.9)
    assert wet["se_clamped"] is True and wet["se"] == 1.0 and wet["density_clamped"] is False
    assert acres.soil_state("loam", 0.2)["se_clamped"] is False
    assert acres.soil_state("loam", 0.2, density_mg_m3=2.0)["density_clamped"] is True
    with pytest.raises(ValueError) as e:
        acres.tyre("loam", 0.2, 1000, radius_m=0.8, width_m=0, inflation_kpa=80)
    assert str(e.value) == cli_error("tyre", "--class", "loam", "--theta", "0.2", "--load-n", "1000",
                                     "--radius-m", "0.8", "--width-m", "0", "--inflation-kpa", "80")
    with pytest.raises(ValueError) as e:
        acres.drawbar(inflation_kpa=10, slips=[0.1])
    assert str(e.value) == cli_error("drawbar", "--inflation-kpa", "10", "--slips", "0.1", "--no-plot")
    with pytest.raises(ValueError) as e:
        acres.drawbar(surface="lava")
    assert str(e.value) == cli_error("drawbar", "--surface", "lava", "--no-plot")
    with pytest.raises(ValueError) as e:
        acres.sweep(cls="loam,peat", slips=[0.1])
    assert str(e.value) == cli_error("sweep", "--class", "loam,peat", "--slips", "0.1", "--csv", "/dev/null")
    with pytest.raises(ValueError):
        acres.sweep(shard=(3, 3))


# ---- dask.distributed (Debian python3-distributed) -----------------------------------------------------------------

def shard_of(grid, index, count):
    import acres as module  # imported in the worker process
    return module.sweep(shard=(index, count), **grid)


def test_sweep_maps_over_a_dask_local_cluster():
    from dask.distributed import Client, LocalCluster

    grid = dict(cls=["loam", "clay"], condition=["firm", "wet"], slips=[0.1, 0.2, 0.3])
    count = 3
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        futures = client.map(shard_of, [grid] * count, range(count), [count] * count)
        parts = client.gather(futures)
    merged = pandas.concat(parts).sort_values("point").reset_index(drop=True)
    pandas.testing.assert_frame_equal(merged, acres.sweep(**grid))
    assert len(merged) == 12
