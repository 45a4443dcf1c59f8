"""mareaDictionary prints, lists and changes entries of a case's dictionaries, keeping every
comment and the layout of the file (only the value changes); a missing file or entry and
a bad value are clear errors that leave the file as it was. etc/RunFunctions'
getApplication reads 'application:' through it."""
import os
import subprocess

from mareaCase import BIN_DIR, SOURCE_DIR, check, prepare, run

case = prepare("tutorials/damBreak", "mareaDictionary")
control = f"{case}/system/controlDict"
with open(control) as f:
    original = f.read()

check(run("mareaDictionary", case, "-entry", "endTime", "system/controlDict").strip() == "6.2",
      "-entry endTime prints 6.2")
check(run("mareaDictionary", case, "-entry", "functions/front/maxHeight", "system/controlDict").strip() == "0.1",
      "-entry a/b/c reads a nested entry")
keys = run("mareaDictionary", case, "-keywords", "system/controlDict").split()
check(keys[:3] == ["application", "startFrom", "startTime"] and "functions" in keys, f"-keywords lists the keys")
check(run("mareaDictionary", case, "-entry", "functions/front", "-keywords", "system/controlDict").split()
      == ["type", "direction", "maxHeight"], "-keywords of a sub-dictionary")

run("mareaDictionary", case, "-entry", "endTime", "-set", "0.5", "system/controlDict")
with open(control) as f:
    edited = f.read()
check(edited == original.replace("endTime:        6.2            # s", "endTime:        0.5            # s"),
      "-set changes the value only: comments and alignment stay")
run("mareaDictionary", case, "-entry", "functions/front/direction", "-set", "(-1 0)", "system/controlDict")
check(run("mareaDictionary", case, "-entry", "functions/front/direction", "system/controlDict").strip() == "(-1 0)",
      "-set of a nested entry reads back")

with open(control) as f:
    before = f.read()
for args, pattern in [(["-entry", "endTmie"], "did you mean 'endTime'"),
                      (["-entry", "endTmie", "-set", "1"], "did you mean 'endTime'"),
                      (["-entry", "functions", "-set", "1"], "sub-dictionary"),
                      (["-entry", "endTime", "-set", "[1, 2"], "not valid YAML")]:
    out = run("mareaDictionary", case, *args, "system/controlDict", expect=1)
    check(pattern in out and "--> marea error" in out, f"mareaDictionary {' '.join(args)}: {pattern!r}")
with open(control) as f:
    check(f.read() == before, "a refused -set leaves the file as it was")
out = run("mareaDictionary", case, "-entry", "endTime", "system/controlDcit", expect=1)
check("cannot open" in out and "system/controlDcit" in out, "a missing file names it")


def get_application(directory):
    script = f'. "{SOURCE_DIR}/etc/RunFunctions" && cd "{directory}" && getApplication'
    env = dict(os.environ, PATH=f"{BIN_DIR}:{os.environ['PATH']}")
    result = subprocess.run(["bash", "-c", script], capture_output=True, text=True, env=env, timeout=60)
    return result.returncode, result.stdout.strip(), result.stderr


check(get_application(case)[:2] == (0, "wcsph"), "getApplication prints wcsph")
with open(control, "w") as f:
    f.write(before.replace("application:    wcsph", 'application:    "wcsph"   # quoted, commented'))
check(get_application(case)[:2] == (0, "wcsph"), "getApplication reads a quoted value with a comment")
with open(control, "w") as f:
    f.write(before.replace("application:    wcsph\n", ""))
code, out, err = get_application(case)
check(code != 0 and out == "" and "application" in err, f"getApplication without the entry fails clearly: {err}")
code, out, err = get_application(os.path.dirname(case))
check(code != 0 and "controlDict" in err, "getApplication outside a case fails clearly")
