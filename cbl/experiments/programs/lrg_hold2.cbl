# The hold action of S_lrght2 (schemas/localize_reach_grasp.cbl, eq. 7.17), after the two-contact
# grasp of lrg_grasp2: the grasp force controller squeezes r1 against r23 for 1 s. On the table
# neither its convergence nor its objective says whether the grasp holds: the table's reaction is
# part of the contact forces, so the hold objective (the internal forces against sigma_c, as cbl
# experiment hold reads them) reads 0.57-0.67 N on the lying box after the squeeze, over its
# 0.4 N threshold, and 0.10 N once 1.2 cm up, and the controller's error stays where the table
# holds it (measured, seed 0: `until held` failed on all 6 grasps that held in 11 trials,
# `until converged` stalled on the standing box). The lift after it judges the hold `while held`.
use dexter

run pi_gf|(r1, r23) for 1
