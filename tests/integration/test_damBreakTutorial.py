"""The dam-break tutorial as a user runs it (section 5.3 of the paper, to t = 6.2 s): every write
time is written, no particle passes a wall at any of them, and the particles and their mass are
those of constant/particles.h5."""
from mareaCase import case_dictionary, check, check_contained_and_conserved, prepare, region_box, run, time_directories

case = prepare("tutorials/damBreak", "damBreakTutorial")
run("genParticles", case)
run("wcsph", case)
control = case_dictionary(case, "system/controlDict")
end, interval = control.number("endTime"), control.number("writeInterval")
writes = round(end / interval)
times = time_directories(case)
check(float(times[-1]) == end and len(times) == writes,
      f"{writes} write times to {end:g} s: {len(times)}, last {times[-1]}")
check_contained_and_conserved(case, *region_box(case, "tank"), "tank")
