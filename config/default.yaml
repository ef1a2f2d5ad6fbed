# ropewrap controller defaults (paper §IV-D and §V). A scenario's `controller:` map overrides
# any of these keys. Units are in the key names.
K_PR_m_per_mm: 0.001        # R_{n+1} = R_n - K_PR * (h - t_R), h and t_R in mm
K_Pa_m: 0.04                # a_{n+1} = a_n - K_Pa * q_a
t_R_rope_diameters: 1.5     # t_R = 1.5 d: radial stop when h <= t_R
t_a: 0.05                   # advance stop when |q_a,n - q_a,n-1| < t_a (or q_a = 0)
q_a_zero: 0.13              # q_a below this counts as 0: a gap under 0.15 d (every uncrossed wrap measuring up to 0.13 was tight by the truth)
crossed_max_q_a: 0.25       # perception's crossing flag with q_a >= this is read as a gap (stiff ropes)
steady_max_q_a: 0.333       # a steady q_a above this (gap wider than d/2: q_a = g / (g + d)) is not a learnt advance
bracket_resolution_rope_diameters: 0.5  # a gap up to steady_max_q_a at an a within 0.5 d above one whose turn went back: learnt there
sprung_gap_excess_rope_diameters: 2  # a gap wider than max(a, 0) + 2 d: the turn sprang off a loose helix, and R goes to R_min
R_retry_step_mm: 5          # a first spiral on the drape that lost the rope runs again with R 5 mm smaller (the paper's R step for an infeasible path)
a0_mm: 20                   # first advance
R0_rod_radii: 1.5           # first R = 1.5 r_rod (also R's upper bound)
R_min_rod_radii: 1.0        # R's lower bound (the authors' code had none)
a_min_mm: -30               # a's bounds (the authors' code had none)
a_max_mm: 40
a_unreachable_step_mm: 5    # an a the arm cannot lay moves toward 0 by this until it can (0: stop unreachable)
Lprime_min_mm: 20           # L' search range
Lprime_max_mm: 60
collision_padding_mm: 3     # the planner keeps the robot 3 mm from the rod and the table (6 mm between two links)
max_wraps: 8                # wrap limit of a session
hold_below_rod_mm: 40       # with `hold: right_arm`: the right arm takes the fixed section this far below the rod
hold_along_rod_mm: 30       # and this far along it, away from the wrap zone (the section slants down to the grasp)
repick_look_every_s: 0.3   # after a missed pick: look every 0.3 s (standing still) until the section is still:
repick_still_tolerance_mm: 2  # its grasp point moved at most 2 mm between two looks,
repick_still_max_s: 6       # for at most 6 s (then plan on the last look)
