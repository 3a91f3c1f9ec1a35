# Hostile input at the Python door (issue 24, class 1): every probe ends in ValueError or TypeError naming the
# keyword; nothing crashes, hangs or ignores Ctrl-C; NUL in a path and locale-bound number parsing are refused or
# avoided. The probes that could kill the interpreter run in a child process, so that a crash fails one test.
import os
import signal
import subprocess
import sys
import tempfile
import textwrap
import time

import pytest

import acres
from conftest import BUILD


def run_child(code, env=None, timeout=60):
    """Runs code in a fresh interpreter with the module on the path; returns the CompletedProcess."""
    full_env = dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python"))
    full_env.update(env or {})
    return subprocess.run([sys.executable, "-c", textwrap.dedent(code)], capture_output=True, text=True,
                          env=full_env, timeout=timeout)


# ---- Lists that hold themselves, nest deep or run long ------------------------------------------------------------

def test_a_list_that_holds_itself_or_nests_deep_is_a_type_error_not_a_crash():
    child = run_child("""
        import sys, acres
        a = []
        a.append(a)
        deep = [0.1]
        for _ in range(100000):
            deep = [deep]
        for probe in (a, deep):
            try:
                acres.drawbar_csv(slips=probe)
            except TypeError as e:
                assert "slips" in str(e), e
            else:
                sys.exit("accepted")
        print("ok")
    """)
    assert child.returncode == 0, child.stderr
    assert child.stdout.strip() == "ok"


def test_a_list_longer_than_the_limit_is_refused_at_once():
    start = time.monotonic()
    with pytest.raises(ValueError) as e:
        acres.drawbar_csv(slips=[0.1] * 1000000)
    assert "slips" in str(e.value) and "at most 100001" in str(e.value)
    assert time.monotonic() - start < 5


def test_ctrl_c_interrupts_a_long_drawbar_series():
    # 100,000 points take minutes; SIGINT after 1 s must end it as KeyboardInterrupt within a few seconds.
    child = subprocess.Popen([sys.executable, "-c", textwrap.dedent("""
        import acres, signal, sys
        # A terminal's Ctrl-C: Python leaves SIGINT ignored when it starts ignored (CI started with & by a script).
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print("start", flush=True)
        try:
            acres.drawbar_csv(slips=[0.1 + 0.000001 * i for i in range(100000)])
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(0)
        sys.exit("finished without the interrupt")
    """)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env=dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python")))
    assert child.stdout.readline().strip() == "start"
    time.sleep(1.0)
    sent = time.monotonic()
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=30)
    assert child.returncode == 0, err
    assert "interrupted" in out
    assert time.monotonic() - sent < 10


def test_ctrl_c_interrupts_a_sweep():
    child = subprocess.Popen([sys.executable, "-c", textwrap.dedent("""
        import acres, signal, sys
        # A terminal's Ctrl-C: Python leaves SIGINT ignored when it starts ignored (CI started with & by a script).
        signal.signal(signal.SIGINT, signal.default_int_handler)
        print("start", flush=True)
        try:
            acres.sweep_csv(slips="0.05:0.9:0.0001", speed=[1, 2, 3, 4])
        except KeyboardInterrupt:
            print("interrupted", flush=True)
            sys.exit(0)
        sys.exit("finished without the interrupt")
    """)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env=dict(os.environ, PYTHONPATH=os.path.join(BUILD, "python")))
    assert child.stdout.readline().strip() == "start"
    time.sleep(1.0)
    child.send_signal(signal.SIGINT)
    out, err = child.communicate(timeout=30)
    assert child.returncode == 0, err
    assert "interrupted" in out


# ---- Types, integers, NUL --------------------------------------------------------------------------------------

@pytest.mark.parametrize("keywords, name", [
    ({"vehicle": 3}, "vehicle"),
    ({"config": ["a"]}, "config"),
    ({"mode": 1.5}, "mode"),
    ({"ruts": "yes"}, "ruts"),
    ({"slips": {"a": 1}}, "slips"),
    ({"gear": "4", "mode": "set-pull"}, "gear"),
    ({"gear": 2.7, "mode": "set-pull"}, "gear"),
    ({"gear": 1e300, "mode": "set-pull"}, "gear"),
])
def test_a_wrong_type_is_a_type_error_naming_the_keyword(keywords, name):
    with pytest.raises(TypeError) as e:
        acres.drawbar_csv(**keywords)
    assert name in str(e.value)
    assert "Unable to cast" not in str(e.value)


def test_integers_must_be_integers_in_range():
    for gear in (-5, -1, 10**30):
        with pytest.raises(ValueError) as e:
            acres.drawbar_csv(mode="set-pull", pulls=[0.3], gear=gear)
        assert "gear" in str(e.value)
    with pytest.raises(TypeError):
        acres.sweep_csv(slips=[0.1], jobs=2.0)
    with pytest.raises(ValueError):
        acres.sweep_csv(slips=[0.1], shard=(0, 10**30))
    with pytest.raises(TypeError):
        acres.tyre("loam", 0.2, 1000, radius_m="big")


def test_a_nul_in_a_path_is_refused_not_cut():
    with tempfile.TemporaryDirectory() as tmp:
        good = os.path.join(tmp, "cfg.json")
        with open(good, "w") as f:
            f.write("{}")
        for keywords in ({"config": good + "\0ignored"}, {"cls": "loam\0x"}):
            with pytest.raises(ValueError) as e:
                acres.drawbar_csv(**keywords)
            assert "NUL" in str(e.value)
            assert list(keywords)[0] in str(e.value)


# ---- Counts ---------------------------------------------------------------------------------------------------

def test_a_sweep_whose_point_count_overflows_is_a_value_error():
    child = run_child("""
        import acres
        for call in (acres.sweep_points, acres.sweep_csv):
            try:
                call(slips="0:0.9:0.00001", speed="0.1:15:0.001", slope_pct="-30:30:0.001",
                     ballast_kg="0:10000:0.1", wetness="0:1:0.0001")
            except ValueError as e:
                assert "points" in str(e), e
            else:
                raise SystemExit("accepted")
        print("ok")
    """)
    assert child.returncode == 0, child.stderr
    assert child.stdout.strip() == "ok"


# ---- Locale -----------------------------------------------------------------------------------------------------

def test_numbers_parse_under_a_decimal_comma_locale():
    # A host application may set a locale with a decimal comma through the C library; the module's numbers must
    # not follow it. de_DE is compiled into a private folder when the system has none.
    with tempfile.TemporaryDirectory() as tmp:
        made = subprocess.run(["localedef", "-i", "de_DE", "-f", "UTF-8", os.path.join(tmp, "de_DE.UTF-8")],
                              capture_output=True)
        if made.returncode not in (0, 1) or not os.path.isdir(os.path.join(tmp, "de_DE.UTF-8")):
            pytest.skip("localedef cannot make de_DE.UTF-8 here")
        child = run_child("""
            import ctypes, ctypes.util, acres
            libc = ctypes.CDLL(ctypes.util.find_library("c"))
            libc.setlocale.restype = ctypes.c_char_p
            assert libc.setlocale(6, b"de_DE.UTF-8") is not None  # LC_ALL
            assert libc.localeconv is not None
            text = acres.drawbar_csv(slips=[0.15, 0.25], speed=1.5, dt=0.005)
            rows = text.strip().split("\\n")
            assert len(rows) == 3, text
            assert rows[1].startswith("0.15,"), rows[1]
            print("ok")
        """, env={"LOCPATH": tmp})
        assert child.returncode == 0, child.stderr
        assert child.stdout.strip() == "ok"
