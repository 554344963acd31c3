"""The FMU's platforms, from the packaged file: both binaries in one .fmu, the Linux binary's
glibc floor, stripped binaries, the Windows DLL's exports and imports, and the DLL run under
Wine by a small C master (tests/c/fmu_driver.c, cross-compiled with mingw-w64) through a
fishhook, compared with the Linux binary run by fmpy and by the same driver built natively
(to the bit on Linux; to 1e-12 of each output's peak under Wine, whose C runtime rounds some
transcendental functions in the last bit otherwise than glibc).

Debian 12's Wine 8.0 has no bcryptprimitives.dll (Windows 10 and later have it; Rust's standard
library imports its ProcessPrng), so the test builds a stand-in of that one function beside the
driver (tests/c/wine_bcryptprimitives.c); the packaged DLL is run as it is.

Needs what tools/build-fmu installs through tools/setup-platforms: binutils' objdump, Debian's
gcc-mingw-w64-x86-64 and wine64. Wine keeps its prefix outside the repository
(CHASSIS_WINEPREFIX, else ~/.cache/chassis-fmu/wine64); its first start creates it (~20 s).
"""
import os
import re
import shutil
import subprocess
import zipfile
from pathlib import Path

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = Path(__file__).resolve().parents[2]
DRIVER = ROOT / "tests" / "c" / "fmu_driver.c"
WINE_SHIM = ROOT / "tests" / "c" / "wine_bcryptprimitives.c"
LINUX, WINDOWS = "binaries/linux64/Chassis.so", "binaries/win64/Chassis.dll"
MINGW = "x86_64-w64-mingw32-gcc"
WINE = "/usr/lib/wine/wine64"
# DLLs every Windows x86-64 has (the system's own, and its API sets): the DLL may import
# nothing else, in particular no mingw runtime (libgcc_s_seh-1.dll, libwinpthread-1.dll).
WINDOWS_SYSTEM_DLLS = {"kernel32.dll", "ntdll.dll", "msvcrt.dll", "userenv.dll", "ws2_32.dll",
                       "bcryptprimitives.dll", "advapi32.dll", "bcrypt.dll", "shell32.dll"}

# the fishhook driven through the C API (the README's main job, at a fixed amplitude)
FISHHOOK = {"vehicle.preset": "smallSuv", "manoeuvre.kind": "fishhook",
            "vehicle.initialSpeed": 50 * 0.44704, "manoeuvre.amplitude": np.radians(150.0)}
STOP, H = 4.0, 0.01


def glibc_floor():
    """The floor tools/build-fmu links against (stated once there), as (major, minor)."""
    text = (ROOT / "tools" / "build-fmu").read_text()
    m = re.search(r"^glibc_floor=(\d+)\.(\d+)$", text, re.M)
    assert m, "tools/build-fmu states glibc_floor=X.Y"
    return int(m.group(1)), int(m.group(2))


def tool(name):
    path = shutil.which(name) or (name if os.path.exists(name) else None)
    if path is None:
        pytest.fail(f"{name} not found: tools/setup-platforms installs it")
    return path


@pytest.fixture(scope="module")
def unpacked(fmu_path, tmp_path_factory):
    """The packaged FMU, unzipped (a private copy: others may rebuild fmu/ meanwhile)."""
    d = tmp_path_factory.mktemp("unpacked")
    with zipfile.ZipFile(fmu_path) as z:
        z.extractall(d)
    shutil.copyfile(fmu_path, d / "Chassis.fmu")
    return d


def objdump(*args):
    return subprocess.run([tool("objdump"), *map(str, args)], check=True, capture_output=True,
                          text=True).stdout


def test_fmu_holds_both_binaries_and_validates(unpacked):
    with zipfile.ZipFile(unpacked / "Chassis.fmu") as z:
        names = set(z.namelist())
    assert {LINUX, WINDOWS} <= names
    assert validate_fmu(str(unpacked / "Chassis.fmu")) == []
    assert "elf64-x86-64" in objdump("-f", unpacked / LINUX)
    assert "pei-x86-64" in objdump("-f", unpacked / WINDOWS)


def test_every_fmu_the_project_builds_has_both_binaries():
    """tools/build-fmu packages Trivial.fmu like Chassis.fmu, with the Linux and the Windows binary."""
    trivial = ROOT / "fmu" / "Trivial.fmu"
    assert trivial.exists(), "tools/build-fmu writes fmu/Trivial.fmu"
    with zipfile.ZipFile(trivial) as z:
        assert {"binaries/linux64/Trivial.so", "binaries/win64/Trivial.dll"} <= set(z.namelist())
    assert validate_fmu(str(trivial)) == []


def test_linux_binary_needs_nothing_past_the_glibc_floor(unpacked):
    floor = glibc_floor()
    versions = {tuple(map(int, v.split(".")))
                for v in re.findall(r"\bGLIBC_(\d+(?:\.\d+)+)\b", objdump("-T", unpacked / LINUX))}
    assert versions, "the .so imports versioned glibc symbols"
    newest = max(versions)
    assert newest[:2] <= floor, f"needs GLIBC_{'.'.join(map(str, newest))}, past the floor {floor}"
    # no C++ runtime or other shared library beyond glibc's own
    needed = set(re.findall(r"NEEDED\s+(\S+)", objdump("-p", unpacked / LINUX)))
    assert needed <= {"libc.so.6", "libm.so.6", "libgcc_s.so.1", "libpthread.so.0", "libdl.so.2",
                      "ld-linux-x86-64.so.2"}, needed


@pytest.mark.parametrize("binary", [LINUX, WINDOWS])
def test_packaged_binaries_are_stripped(unpacked, binary):
    sections = re.findall(r"^\s*\d+\s+(\S+)", objdump("-h", unpacked / binary), re.M)
    assert sections
    assert not [s for s in sections if s.startswith((".debug", ".zdebug"))], sections
    # no symbol table beside the dynamic exports
    assert "no symbols" in subprocess.run([tool("objdump"), "-t", str(unpacked / binary)],
                                          capture_output=True, text=True).stdout


def dll_exports_and_imports(path):
    text = objdump("-p", path)
    imports = {m.lower() for m in re.findall(r"DLL Name: (\S+)", text)}
    table = text.split("[Ordinal/Name Pointer] Table", 1)[1].split("\n\n", 1)[0]
    exports = set(re.findall(r"\]\s+(\w+)\s*$", table, re.M))
    return exports, imports


def test_dll_exports_what_the_so_exports_and_imports_only_windows(unpacked):
    exports, imports = dll_exports_and_imports(unpacked / WINDOWS)
    so_exports = {m for m in re.findall(r"\s(fmi2\w+)\s*$", objdump("-T", unpacked / LINUX), re.M)}
    # Every function of FMI 2.0 (fmi2Functions.h: the common, Model Exchange and Co-Simulation
    # ones), in both binaries.
    assert len(so_exports) == 44 and exports == so_exports
    unexpected = {d for d in imports if d not in WINDOWS_SYSTEM_DLLS and not d.startswith("api-ms-win-")}
    assert not unexpected, f"the DLL needs non-system DLLs: {unexpected}"


# --------------------------------------------------------------------------------------------
# the DLL through the C API, under Wine

def bits(x):
    return np.float64(x).view(np.uint64).item().__format__("016x")


def driver_arguments(md, variables, library, resources_uri):
    args = [str(library), md.guid, resources_uri, bits(STOP), bits(H)]
    for name, value in FISHHOOK.items():
        v = variables[name]
        if v.type == "Enumeration":
            item = next(i for i in v.declaredType.items if i.name == value)
            args.append(f"i:{v.valueReference}={int(item.value)}")
        else:
            args.append(f"r:{v.valueReference}={bits(value)}")
    outputs = [v for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    return args + ["--"] + [str(v.valueReference) for v in outputs], [v.name for v in outputs]


def parse_driver(stdout, names):
    rows = [line.split() for line in stdout.splitlines()]
    assert rows and all(r[0] == "0" for r in rows), "every call returned fmi2OK"
    data = np.array([[int(x, 16) for x in r[1:]] for r in rows], dtype=np.uint64).view(np.float64)
    return data[:, 0], {n: data[:, i + 1] for i, n in enumerate(names)}


def log_errors(stderr):
    """The FMU's log lines at fmi2Warning or worse, and the driver's own complaints (Wine's
    messages about its prefix are neither)."""
    return [line for line in stderr.splitlines()
            if (line.startswith("log ") and not line.startswith("log 0 ")) or line.startswith("fmu_driver:")]


@pytest.fixture(scope="module")
def fmpy_fishhook(unpacked, md, variables):
    start = {n: (int(next(i.value for i in variables[n].declaredType.items if i.name == v))
                 if variables[n].type == "Enumeration" else v) for n, v in FISHHOOK.items()}
    names = [v.name for v in md.modelVariables if v.causality == "output" and v.type == "Real"]
    res = simulate_fmu(str(unpacked / "Chassis.fmu"), stop_time=STOP, step_size=H, output_interval=H,
                       start_values=start, output=names)
    return res["time"], {n: res[n] for n in names}


@pytest.fixture(scope="module")
def native_fishhook(unpacked, md, variables, tmp_path_factory):
    exe = tmp_path_factory.mktemp("native") / "fmu_driver"
    include = Path(__import__("fmpy").__file__).parent / "c-code"
    subprocess.run([tool("gcc"), "-std=c99", "-Wall", "-Werror", "-O1", f"-I{include}", str(DRIVER),
                    "-o", str(exe), "-ldl"], check=True)
    args, names = driver_arguments(md, variables, unpacked / LINUX, (unpacked / "resources").as_uri())
    run = subprocess.run([str(exe), *args], capture_output=True, text=True, timeout=120)
    assert run.returncode == 0, run.stderr
    assert log_errors(run.stderr) == []
    return parse_driver(run.stdout, names)


def wine_path(path):
    return "Z:" + str(path).replace("/", "\\")


@pytest.fixture(scope="module")
def wine_fishhook(unpacked, md, variables, tmp_path_factory):
    exe = tmp_path_factory.mktemp("win64") / "fmu_driver.exe"
    include = Path(__import__("fmpy").__file__).parent / "c-code"
    subprocess.run([tool(MINGW), "-std=c99", "-Wall", "-Werror", "-O1", "-static", f"-I{include}",
                    str(DRIVER), "-o", str(exe)], check=True)
    # Wine 8.0 (Debian 12) lacks bcryptprimitives.dll, which every Windows 10+ has and Rust's
    # std imports: a stand-in beside the driver (tests/c/wine_bcryptprimitives.c), test only
    subprocess.run([tool(MINGW), "-std=c99", "-Wall", "-Werror", "-O1", "-shared", "-static",
                    str(WINE_SHIM), "-o", str(exe.parent / "bcryptprimitives.dll"), "-ladvapi32"], check=True)
    prefix = Path(os.environ.get("CHASSIS_WINEPREFIX", Path.home() / ".cache" / "chassis-fmu" / "wine64"))
    prefix.parent.mkdir(parents=True, exist_ok=True)
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    env.update(WINEPREFIX=str(prefix), WINEDEBUG="-all", WINEARCH="win64",
               WINEDLLOVERRIDES="mscoree,mshtml=")   # no Mono/Gecko install prompts
    resources_uri = "file:///Z:" + str(unpacked / "resources")
    args, names = driver_arguments(md, variables, wine_path(unpacked / WINDOWS), resources_uri)
    run = subprocess.run([tool(WINE), str(exe), *args], capture_output=True, text=True, env=env,
                         timeout=600)
    assert run.returncode == 0, run.stderr
    assert log_errors(run.stderr) == []
    return parse_driver(run.stdout, names)


def test_native_driver_equals_fmpy(native_fishhook, fmpy_fishhook):
    """The driver makes the calls fmpy makes: on the same Linux binary, the same bits."""
    t, out = native_fishhook
    t_ref, ref = fmpy_fishhook
    np.testing.assert_array_equal(t, t_ref)
    for name in ref:
        np.testing.assert_array_equal(out[name], ref[name], err_msg=name)


def test_windows_dll_under_wine_equals_linux(wine_fishhook, native_fishhook):
    t, out = wine_fishhook
    t_ref, ref = native_fishhook
    np.testing.assert_array_equal(t, t_ref)
    assert t[-1] == pytest.approx(STOP)
    # the fishhook was driven: the steering reached +-amplitude and the body rolled both ways
    steer = ref["steer.appliedSteeringWheelAngle"]
    assert steer.max() == pytest.approx(FISHHOOK["manoeuvre.amplitude"], rel=1e-9)
    assert steer.min() == pytest.approx(-FISHHOOK["manoeuvre.amplitude"], rel=1e-9)
    assert ref["body.roll"].max() > 0.05 and ref["body.roll"].min() < -0.05
    # Equal to 1e-12 of each output's peak magnitude (1 where smaller): not to the bit, since
    # the DLL's C runtime (mingw-w64 over msvcrt) rounds some transcendental functions in the
    # last bit otherwise than glibc. On this fishhook the two agree to the bit up to 1.17 s and
    # differ by at most 1.3e-13 of an output's peak after it (tyre.*.Fx, at the fishhook's
    # steering reversal).
    for name in ref:
        scale = max(1.0, float(np.max(np.abs(ref[name]))))
        np.testing.assert_allclose(out[name], ref[name], rtol=0, atol=1e-12 * scale, err_msg=name)
