"""Hostile input (issue 8): every file of corpus/ (malformed case files, and meshes read
through a 3D case written around them) and every malformed --set gives exit code 2 and
one line on stderr naming the file or key, the place and the problem; none crashes
(a signal, or an AddressSanitizer / UndefinedBehaviorSanitizer report, fails the check).

usage: python3 hostile_input_check.py MPS WORKDIR
"""
import json
import os
import shutil
import subprocess
import sys

mps, work = sys.argv[1:3]
corpus = os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus")
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)

# What each message must say, besides naming its file.
expected = {
    "case_truncated.json": "not valid JSON",
    "case_empty.json": "not valid JSON",
    "case_binary_garbage.json": "not valid JSON",
    "case_nan_literal.json": "not valid JSON",
    "case_infinite_number.json": "number overflow",
    "case_deep_nesting.json": "nested deeper",
    "case_not_an_object.json": "must be a JSON object",
    "case_negative_dt.json": "time.dt",
    "case_beta_out_of_range.json": "solver.beta",
    "case_dimension_wrong_type.json": "dimension",
    "case_huge_integer.json": "wall_layers",
    "case_huge_particle_count.json": "limits.max_particles",
    "case_huge_domain.json": "limits.max_memory_mb",
    "case_far_from_origin.json": "geometry.fluid_boxes.0.min",
    "case_tiny_dt.json": "time.dt",
    "case_tiny_output_interval.json": "time.output_interval",
    "case_vector_with_string.json": "geometry.fluid_boxes.0.max",
    "case_unknown_key.json": "checkpoint.every_step",
    "case_limits_out_of_range.json": "limits.max_particles",
    "case_too_many_steps.json": "limits.max_steps",
    "mesh_stl_truncated.stl": "announces 1000 triangles",
    "mesh_stl_huge_count.stl": "triangles",
    "mesh_stl_empty.stl": "truncated",
    "mesh_stl_nan.stl": "NaN",
    "mesh_stl_garbage.stl": "stl",
    "mesh_ply_huge_count.ply": "more than 5e7",
    "mesh_ply_truncated.ply": "truncated",
    "mesh_ply_bad_index.ply": "ply",
    "mesh_ply_no_end_header.ply": "end_header",
    "mesh_ply_property_before_element.ply": "a property before any element",  # CGAL crashed (fuzzing)
    "mesh_ply_integer_coordinate.ply": "property 'y' is of type 'int16'",  # CGAL crashed (fuzzing)
    "mesh_ply_vertices_without_x.ply": "element 'vertices' has no property 'x'",  # CGAL crashed (fuzzing)
    "mesh_ply_halfedge_without_target.ply": "element 'halfedge' has no property 'target'",
    "mesh_ply_no_format_line.ply": "line 2: must be 'format",
    "mesh_ply_wide_list_count.ply": "counts its entries in 'int'",  # CGAL allocated 8 GB (fuzzing)
    "mesh_off_huge_count.off": "announces 4000000 vertices",  # CGAL resizes to the counts first
    "mesh_off_face_longer_than_its_line.off": "a face announces 2000000000 corners",  # CGAL allocated 16 GB
    "mesh_off_huge_edge_count.off": "count '2000000000' is more than 5e7",  # CGAL overflowed an int (fuzzing)
    "mesh_off_face_on_the_header_line.off": "line 2: a face announces 2000000000000 corners",  # CGAL: UB (fuzzing)
    "mesh_off_texture_variant.off": "not a plain ASCII OFF file",  # CGAL read past the line (fuzzing)
    "mesh_off_huge_index.off": "a face names vertex 3.33333333333333e+19 of 3",  # CGAL: UB cast (fuzzing)
    "mesh_off_keyword_then_comment.off": "the keyword must be followed by a space",  # CGAL: 3 vertices, UB cast (fuzzing)
    "mesh_obj_bad_index.obj": "obj",
    "mesh_obj_infinite.obj": "obj",
    "mesh_obj_garbage.obj": "obj",
}


def mesh_case(mesh):
    """A valid 3D case whose one solid is the mesh: only the mesh is wrong."""
    case = {
        "name": "hostile_mesh", "dimension": 3, "l0": 0.05,
        "time": {"dt": 0.001, "end": 0.01, "output_interval": 0.01},
        "geometry": {"solids": [{"file": mesh}],
                     "fluid_boxes": [{"min": [0, 0, 0], "max": [0.2, 0.2, 0.2]}]},
    }
    path = os.path.join(work, os.path.basename(mesh) + ".case.json")
    with open(path, "w") as f:
        json.dump(case, f)
    return path


hydrostatic = os.path.join(corpus, "..", "..", "checkpoint", "tiny_dam_break.json")
attempts = []
for name in sorted(os.listdir(corpus)):
    path = os.path.join(corpus, name)
    case = path if name.startswith("case_") else mesh_case(path)
    attempts.append((name, [case], [name, expected.get(name, "?")]))
# --set: NaN, Inf, out-of-range, garbage, bad paths.
for assignment, field in [("l0=nan", "l0"), ("l0=1e999", "l0"), ("time.dt=-1", "time.dt"),
                          ("solver.beta=\x7f\xfe", "solver.beta"), ("probes.99.position=[0,0]", "probes"),
                          ("=3", "dotted.key"), ("geometry.tanks.0.min.x=1", "geometry.tanks.0.min"),
                          ("limits.max_particles=10", "limits.max_particles")]:
    attempts.append((f"--set {assignment!r}", [hydrostatic, "--set", assignment], [field]))

failures = 0
for what, arguments, needles in attempts:
    out = os.path.join(work, "out")
    done = subprocess.run([mps, "run", *arguments, "--out", out, "--quiet"], capture_output=True, timeout=120)
    stderr = done.stderr.decode("utf-8", "replace")
    lines = stderr.strip().splitlines()
    problems = []
    if done.returncode != 2:
        problems.append(f"exit code {done.returncode}, not 2" + (" (a crash)" if done.returncode < 0 else ""))
    if len(lines) != 1:
        problems.append(f"{len(lines)} lines on stderr, not 1")
    problems += [f"the message does not say '{n}'" for n in needles if n not in stderr]
    if os.path.exists(out):
        problems.append("it wrote an output folder")
    failures += bool(problems)
    print(f"{'FAIL' if problems else 'ok  '} {what}: {lines[0][:200] if lines else ''} {'; '.join(problems)}")
sys.exit(1 if failures else 0)
