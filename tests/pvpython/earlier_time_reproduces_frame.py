"""pv.earlier_time_reproduces_frame: asking for an earlier time and then the later one
again gives the same frames, bit for bit (and different times give different frames).

    pvpython --dr earlier_time_reproduces_frame.py PLUGIN CASE
"""
import sys

import tiny_dam_break as tiny
from tiny_dam_break import check

plugin, case_file = sys.argv[1:3]
tiny.mps_pipeline.load_plugin(plugin)
source = tiny.simulation(case_file)
middle, last = tiny.OUTPUT_TIMES[10], tiny.OUTPUT_TIMES[-1]

first_middle = tiny.frame(source, middle)
first_last = tiny.frame(source, last)      # continues from the cached state
again_middle = tiny.frame(source, middle)  # earlier: runs again from step 0
tiny.frame(source, tiny.OUTPUT_TIMES[15])
again_last = tiny.frame(source, last)

check(first_middle["points"] != first_last["points"], "the frames at two times are the same: time is ignored")
for name in ("points", "velocity", "pressure", "number_density", "free_surface"):
    check(again_middle[name] == first_middle[name], f"{name} at t = {middle} differs after going back")
    check(again_last[name] == first_last[name], f"{name} at t = {last} differs after going back and forward")
print("earlier_time_reproduces_frame: passed")
