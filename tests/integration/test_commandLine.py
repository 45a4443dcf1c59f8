"""Command-line errors of every application in marea's words: an unknown option names the
nearest one and -help; a value out of range names the option and the range it takes (not
CLI11's 'Value 0 not in range 1 to 1.8e308'); -help still prints the options."""
import os
import subprocess

from mareaCase import BIN_DIR, WORK_DIR, check

APPS = ["wcsph", "genParticles", "checkCase", "listTimes", "cloneCase", "mareaDictionary", "postProcess"]


def attempt(app, *args):
    result = subprocess.run([os.path.join(BIN_DIR, app), *args], capture_output=True, text=True, timeout=60,
                            cwd=WORK_DIR if os.path.isdir(WORK_DIR) else None)
    return result.returncode, result.stdout + result.stderr


for app in APPS:
    code, out = attempt(app, "-caes", ".")
    check(code == 1 and f"{app}: unknown option '-caes'" in out and "did you mean '-case'" in out
          and f"{app} -help" in out and "not expected" not in out, f"{app} -caes: unknown option, nearest -case")
    code, out = attempt(app, "-help")
    check(code == 0 and "case" in out, f"{app} -help prints the options")

code, out = attempt("wcsph", "-thread", "1")
check(code == 1 and "did you mean '-threads'" in out, "wcsph -thread 1: did you mean -threads")
code, out = attempt("wcsph", "-threads", "0")
check(code == 1 and "option -threads: expected a whole number >= 1, got '0'" in out and "1.8e308" not in out
      and "OpenMP threads" in out, "wcsph -threads 0: the option, the range and what it is")
code, out = attempt("wcsph", "-case")
check(code == 1 and "option -case" in out and "--case" not in out, "wcsph -case without a value names -case")
code, out = attempt("genParticles", "-maxParticles", "0")
check(code == 1 and "option -maxParticles: expected a number >= 1" in out, "genParticles -maxParticles 0")
