"""pv.model_choices_follow_the_catalogue: the source has one drop-down per model category of
`mps list --json` and no other, each offering (case) and that category's names; and a choice
reaches the solver: WallPressure=hydrostatic gives the last frame that
`mps run --set solver.wall_pressure=hydrostatic` writes, and not the case's own.

    pvpython --dr model_choices_follow_the_catalogue.py PLUGIN MPS CASE OUT
"""
import json
import subprocess
import sys

import tiny_dam_break as tiny
from tiny_dam_break import check

plugin, mps, case_file, out = sys.argv[1:5]
tiny.mps_pipeline.load_plugin(plugin)
source = tiny.simulation(case_file)

listing = json.loads(subprocess.run([mps, "list", "--json"], check=True, capture_output=True, text=True).stdout)
listing.pop("preset")


def property_name(category):
    """free_surface -> FreeSurface: the name pvpython scripts give the drop-down."""
    return "".join(word.capitalize() for word in category.split("_"))


def offered(name):
    return list(source.GetProperty(name).Available)


for category, names in listing.items():
    name = property_name(category)
    check(name in source.ListProperties(), f"no drop-down {name} for the catalogue category {category}")
    check(offered(name)[:1] == ["(case)"] and sorted(offered(name)[1:]) == sorted(names),
          f"{name} offers {offered(name)}, the catalogue has (case) and {sorted(names)}")
drop_downs = {p for p in source.ListProperties() if hasattr(source.GetProperty(p), "Available")
              and offered(p)[:1] == ["(case)"]} - {"Preset"}
check(drop_downs == {property_name(c) for c in listing}, f"drop-downs {sorted(drop_downs)} for {sorted(listing)}")

last = len(tiny.OUTPUT_TIMES) - 1
case_frame = tiny.frame(source, tiny.OUTPUT_TIMES[last])
source.WallPressure = "hydrostatic"
hydrostatic_frame = tiny.frame(source, tiny.OUTPUT_TIMES[last])
tiny.run_mps(mps, case_file, out, ["solver.wall_pressure=hydrostatic"])
written = tiny.written_frame(out, last)
check(hydrostatic_frame["pressure"] != case_frame["pressure"], "WallPressure=hydrostatic left the pressure as it was")
for field in ("points", "pressure"):
    check(hydrostatic_frame[field] == written[field], f"{field} with WallPressure=hydrostatic differs from mps run's")
print("model_choices_follow_the_catalogue: passed")
