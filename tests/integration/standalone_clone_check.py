"""The repository stands on its own (issue 24): a copy of the working tree in a temporary folder, with no
`shared/` folder beside it or above it, runs the main job's study (cases/dam_break_2d/study.py at the coarse
l0 = 0.024 m, no pictures) and the validation check on its output, both from the copy; and no tracked file
outside docs/ and the Markdown notes names the team's desk folder.

The copy takes `git ls-files -co --exclude-standard`: committed, staged and untracked-but-not-ignored
files, so uncommitted work counts and build folders do not travel.

usage: python3 standalone_clone_check.py SOURCE_TREE MPS PVPYTHON
"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run_case import Checks  # noqa: E402

THIS_FILE = "tests/integration/standalone_clone_check.py"  # it spells the pattern it looks for
# A path into the desk folder beside the repository, as a relative path, a quoted path component
# (os.path.join(..., "shared", ...)) or the CMake variable that used to point there.
DESK_REFERENCE = re.compile(rb"\.\./shared\b|[\"']shared[\"']|MPS_SHARED_DIR")


def tree_files(source):
    listed = subprocess.run(["git", "-C", source, "ls-files", "-co", "--exclude-standard", "-z"],
                            check=True, capture_output=True).stdout
    return [p for p in listed.decode().split("\0") if p and os.path.lexists(os.path.join(source, p))]


def desk_references(source, files):
    """file:line of every mention of the desk folder outside docs/ and the Markdown notes."""
    found = []
    for path in files:
        if path.startswith("docs/") or path.endswith(".md") or path == THIS_FILE:
            continue
        full = os.path.join(source, path)
        if os.path.islink(full):
            continue
        with open(full, "rb") as f:
            for number, line in enumerate(f, 1):
                if DESK_REFERENCE.search(line):
                    found.append(f"{path}:{number}")
    return found


def copy_tree(source, files, destination):
    for path in files:
        target = os.path.join(destination, path)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copy2(os.path.join(source, path), target, follow_symlinks=False)


def folders_above(path):
    while True:
        parent = os.path.dirname(path)
        if parent == path:
            return
        path = parent
        yield path


def run(command, cwd):
    """Runs from outside both trees, with no PYTHONPATH into the source tree; returns the exit code."""
    environment = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    print("standalone_clone: " + " ".join(command), flush=True)
    return subprocess.run(command, cwd=cwd, env=environment).returncode


def main():
    source, mps, pvpython = (os.path.abspath(p) for p in sys.argv[1:4])
    checks = Checks()
    files = tree_files(source)
    mentions = desk_references(source, files)
    checks.expect(not mentions, f"no tracked file outside docs/ and *.md names the desk folder {mentions}")

    work = tempfile.mkdtemp(prefix="mps-standalone-")
    repo, out = os.path.join(work, "repo"), os.path.join(work, "out")
    copy_tree(source, files, repo)
    beside = [d for d in folders_above(repo) if os.path.exists(os.path.join(d, "shared"))]
    checks.expect(not beside, f"{len(files)} files copied to {repo}, no shared/ beside or above it {beside}")

    study = run([pvpython, os.path.join(repo, "cases", "dam_break_2d", "study.py"), "--mps", mps,
                 "--out", out, "--l0", "0.024", "--no-render"], work)
    checks.expect(study == 0, f"the copy's study.py --l0 0.024 --no-render exits 0 ({study})")
    if study == 0:
        check = run([pvpython, os.path.join(repo, "tests", "validation", "dam_break_study_check.py"), mps, out,
                     "--study-done"], work)
        checks.expect(check == 0, f"the copy's validation check passes on that study ({check})")
    if checks.failures:
        print(f"standalone_clone: kept {work} for inspection")
    else:
        shutil.rmtree(work)
    checks.finish()


if __name__ == "__main__":
    main()
