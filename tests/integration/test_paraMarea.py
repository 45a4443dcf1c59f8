"""paraMarea (etc/bin/paraMarea) without ParaView, which the test machine lacks: a directory that is
not a case, a case with nothing written, and a missing paraview each stop it with exit status 1
and a message saying what to do; with a stand-in `paraview` on PATH it passes the shared view
etc/paraview/mareaView.py with --script= and the case's .pvd, dx and dimension (read from
system/particleDict) in the environment, and passes other options on."""
import os
import stat
import subprocess

from mareaCase import SOURCE_DIR, WORK_DIR, check, prepare, set_dx

PARAMAREA = os.path.join(SOURCE_DIR, "etc", "bin", "paraMarea")
VIEW = os.path.join(SOURCE_DIR, "etc", "paraview", "mareaView.py")


def para_marea(*args, path):
    env = dict(os.environ, PATH=path)
    result = subprocess.run([PARAMAREA, *args], capture_output=True, text=True, env=env, timeout=60)
    return result.returncode, result.stdout + result.stderr


system_path = "/usr/bin:/bin"
fake_bin = os.path.join(WORK_DIR, "paraMareaBin")
os.makedirs(fake_bin, exist_ok=True)

code, output = para_marea("-case", SOURCE_DIR, path=system_path)
check(code == 1 and "is not a case" in output, f"a directory that is not a case: exit 1, says so ({code})")

case = prepare("tutorials/damBreak", "paraMareaCase")
set_dx(case, 0.05)
code, output = para_marea("-case", case, path=system_path)
check(code == 1 and "run the case first" in output, f"a case with no .pvd: exit 1, says to run it ({code})")

with open(os.path.join(case, "paraMareaCase.pvd"), "w") as f:
    f.write('<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n<Collection>\n'
            '    <DataSet timestep="0.05" group="" part="0" file="0.05/fluid.vtp"/>\n'
            '    <DataSet timestep="0.05" group="" part="1" file="0.05/walls.vtp"/>\n'
            '</Collection>\n</VTKFile>\n')
code, output = para_marea("-case", case, path=system_path)
check(code == 1 and "paraview is not on PATH" in output and "install ParaView" in output,
      f"no paraview on PATH: exit 1, says what to install ({code})")

record = os.path.join(fake_bin, "arguments")
stand_in = os.path.join(fake_bin, "paraview")
with open(stand_in, "w") as f:
    f.write('#!/bin/sh\n{ printf "%s\\n" "$@"; echo "PVD=$MAREA_VIEW_PVD"; echo "DX=$MAREA_VIEW_DX"; '
            f'echo "DIMENSION=$MAREA_VIEW_DIMENSION"; }} > "{record}"\n')
os.chmod(stand_in, os.stat(stand_in).st_mode | stat.S_IXUSR)
code, output = para_marea("-case", case, "--stereo", path=f"{fake_bin}:{system_path}")
check(code == 0, f"with a paraview on PATH: exit 0 ({code}): {output.strip()}")
with open(record) as f:
    lines = f.read().split("\n")
check(f"--script={VIEW}" in lines and "--stereo" in lines,
      f"paraview gets --script={VIEW} and the options passed on: {lines[:2]}")
check(f"PVD={os.path.realpath(case)}/paraMareaCase.pvd" in lines, "the case's .pvd in MAREA_VIEW_PVD")
check("DX=0.05" in lines and "DIMENSION=2" in lines, "dx and the dimension of system/particleDict in the environment")
