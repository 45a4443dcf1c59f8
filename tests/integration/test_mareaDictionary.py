"""mareaDictionary prints, lists, changes and adds entries of a case's dictionaries, keeping every
comment and the layout of the file (only the value changes), also inside a one-line { } map; a
missing file or entry and a bad value are clear errors that leave the file as it was, and so is
an edit that wcsph would refuse (its own message); -expand shows sphSchemes with its preset
taken in. etc/RunFunctions' getApplication reads 'application:' through it."""
import os
import subprocess

from mareaCase import BIN_DIR, SOURCE_DIR, check, edit, prepare, run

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


def text(path):
    with open(f"{case}/{path}") as f:
        return f.read()


def refused(args, path, pattern, what):
    """mareaDictionary refuses the edit with wcsph's message, and leaves the file as it was."""
    kept = text(path)
    out = run("mareaDictionary", case, *args, path, expect=1)
    check(pattern in out and "--> marea error" in out and "is left as it was" in out and text(path) == kept,
          f"{what}: refused ({pattern!r}), {path} unchanged")
    return out


# -add: an absent entry, and a whole function object, written at the end of their dictionaries.
before = text("system/controlDict")
run("mareaDictionary", case, "-entry", "maxDeltaT", "-add", "0.01", "system/controlDict")
check(before.endswith("\n") and text("system/controlDict") == before + "maxDeltaT: 0.01\n",
      "-add writes an absent entry after the file's last one")
run("mareaDictionary", case, "-entry", "functions/probe", "-add", "{type: probes, points: [(0.5 0.5)], fields: [p]}",
    "system/controlDict")
check(run("mareaDictionary", case, "-entry", "functions/probe/fields", "system/controlDict").strip() == "[p]",
      "-add writes a function object into functions")
# -set inside a one-line map (domain is commented out in the tutorial: -add writes it first).
run("mareaDictionary", case, "-entry", "domain", "-add", "{ min: (-0.5 -0.5), max: (4.5 4.5) }",
    "system/particleDict")
run("mareaDictionary", case, "-entry", "domain/max", "-set", "(5 5)", "system/particleDict")
check("domain: { min: (-0.5 -0.5), max: (5 5) }\n" in text("system/particleDict"),
      "-set changes a value inside a one-line { } map")

# What wcsph would refuse is refused, with wcsph's own message.
refused(["-entry", "endTime", "-set", "abc"], "system/controlDict", "key 'endTime': expected a number >= 0, got 'abc'",
        "a word for endTime")
refused(["-entry", "deltaT", "-set", "0"], "system/controlDict", "key 'deltaT': value 0 is out of range",
        "deltaT 0")
refused(["-entry", "functions/probe/fields", "-set", "[pressure]"], "system/controlDict",
        "'pressure' is not a field probes can sample", "a probe field that is not one")
refused(["-entry", "functions/load/type", "-add", "forces"], "system/controlDict", "marea's for it is 'wallForce'",
        "OpenFOAM's forces")
refused(["-entry", "kernel/type", "-add", "wendlandc2"], "system/sphSchemes", "did you mean 'wendlandC2'",
        "a kernel wcsph does not know")
out = refused(["-entry", "internalField", "-set", "uniform (0 0 0)"], "0/U", "expected 2 numbers", "a 3-D velocity")
check("write 'uniform (0 0)'" in out and "the case is 2-D" in out, "and the hint has the case's dimension")

# A case that is broken already: an edit that leaves it as broken is written, with a warning.
edit(f"{case}/0/U", "uniform (0 0)", "uniform (0 0 0)")
out = run("mareaDictionary", case, "-entry", "endTime", "-set", "0.4", "system/controlDict")
check("--> marea warning" in out and "0/U" in out and "expected 2 numbers" in out,
      f"an edit of a case that stops at the same error before and after is written, with the error named")
check(run("mareaDictionary", case, "-entry", "endTime", "system/controlDict").strip() == "0.4", "and written")
out = run("mareaDictionary", case, "-entry", "internalField", "-set", "uniform (0 0)", "0/U")
check("warning" not in out, "the repair is written without a warning")

# -expand: sphSchemes as wcsph reads it, the preset's entries marked with its file and line.
expanded = run("mareaDictionary", case, "-expand", "system/sphSchemes")
check("preset 'seed'" in expanded and "seed.yaml:" in expanded and "type: cubicSpline" in expanded,
      "-expand shows the preset's entries and where they come from")
check(run("mareaDictionary", case, "-expand", "-entry", "viscosity/alpha", "system/sphSchemes").strip() == "0.1",
      "-expand -entry prints one entry of it")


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
