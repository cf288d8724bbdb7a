"""`cmake --install` into a temporary prefix, then the project used from there alone, as a user would:
PATH, PV_PLUGIN_PATH (or PV_PLUGIN_CONFIG_FILE) and PYTHONPATH name only the prefix, the working folder
is an empty temporary one, nothing of the source or build tree is reachable through the environment.
Checks `mps list` and `mps run` on an installed case, that mps resolves the project's libraries inside the
prefix, that the installed cases reach the installed reference data, the plugin in pvpython on a case
(installed_plugin_check.py) and an installed case script (probe_in_pipeline.py, rendering on Xvfb).
Usage: install_prefix_check.py CMAKE BUILD_DIR PVPYTHON"""
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
cmake, build, pvpython = sys.argv[1:4]


def check(condition, message):
    if not condition:
        raise SystemExit("FAILED: " + message)


def run(command, env, cwd):
    result = subprocess.run(command, env=env, cwd=cwd, capture_output=True, text=True)
    check(result.returncode == 0, f"{' '.join(map(str, command))} exited {result.returncode}:\n"
                                  f"{result.stdout}{result.stderr}")
    return result.stdout


with tempfile.TemporaryDirectory(prefix="mps-install-") as top:
    prefix, work = Path(top) / "prefix", Path(top) / "work"
    work.mkdir()
    subprocess.run([cmake, "--install", build, "--prefix", prefix], check=True, stdout=subprocess.DEVNULL)

    plugin_folder = prefix / "lib" / "paraview-5.11" / "plugins" / "MPSPlugin"
    check((plugin_folder / "MPSPlugin.so").is_file(), f"no {plugin_folder}/MPSPlugin.so")
    env = {"PATH": f"{prefix}/bin:/usr/bin:/bin", "HOME": str(work), "OMP_NUM_THREADS": "1",
           "PYTHONPATH": str(prefix / "lib" / "python3" / "dist-packages")}

    listing = run(["mps", "list"], env, work)
    categories = {line for line in listing.splitlines() if not line.startswith(" ")}
    check({"pressure:", "preset:"} <= categories, "mps list printed:\n" + listing)
    ldd = run(["ldd", prefix / "bin" / "mps"], env, work)
    project_libraries = [line.split()[2] for line in ldd.splitlines() if "libmps" in line]
    check(project_libraries and all(p.startswith(str(prefix)) for p in project_libraries),
          "mps resolves its libraries to\n" + ldd)
    cases = prefix / "share" / "mps" / "cases"
    reference = cases / ".." / "data" / "reference"
    check((reference / "buchner_2002" / "buchner_2002_P1.csv").is_file(), f"no reference data in {reference}")
    tiny = ["l0=0.05", "time.dt=0.004", "time.end=0.04", "time.output_interval=0.02"]  # tests/pvpython/tiny_dam_break.py
    sets = [a for o in tiny for a in ("--set", o)]
    run(["mps", "run", cases / "dam_break_2d" / "case_small.json", "--out", "run", "--quiet"] + sets, env, work)
    check((work / "run" / "probes.csv").is_file(), "mps run on the installed case wrote no probes.csv")

    # A copy beside nothing else: pvpython puts the script's folder first on sys.path.
    script = shutil.copy(HERE / "installed_plugin_check.py", work)
    plugins_file = plugin_folder.parent / "MPSPlugin.plugins"
    for variable, value in (("PV_PLUGIN_PATH", plugin_folder), ("PV_PLUGIN_CONFIG_FILE", plugins_file)):
        print(f"{variable}={value}:", run([pvpython, "--dr", script, prefix], env | {variable: str(value)}, work),
              end="")
    # An installed case script, rendering through the installed display wrapper (ParaView renders through X).
    plugin_env = env | {"PV_PLUGIN_PATH": str(plugin_folder)}
    run([prefix / "share" / "mps" / "scripts" / "with_display.sh", pvpython,
         cases / "dam_break_2d" / "probe_in_pipeline.py", "--out", "pipeline"] + sets, plugin_env, work)
    for name in ("probe_history.csv", "probe_history.png", "snapshot.png"):
        check((work / "pipeline" / name).stat().st_size > 100, f"probe_in_pipeline.py wrote no {name}")
print("installed prefix: mps list and run, its libraries, the reference data, the plugin in pvpython and a case script"
      " all from the prefix")
