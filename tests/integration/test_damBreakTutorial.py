"""The dam-break tutorial as a user runs it (section 5.3 of the paper, to t = 6.2 s): no particle
passes a wall at any write time, and the total fluid mass is conserved exactly."""
from mareaCase import check, check_contained_and_conserved, prepare, run, time_directories

case = prepare("tutorials/damBreak", "damBreakTutorial")
run("genParticles", case)
run("wcsph", case)
times = time_directories(case)
check(times[-1] == "6.2" and len(times) == 124, f"124 write times to 6.2 s: {len(times)}, last {times[-1]}")
check_contained_and_conserved(case, (0, 0), (4, 4), "tank")
