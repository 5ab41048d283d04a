# The hold action of S_lrght2 (schemas/localize_reach_grasp.cbl, eq. 7.17), after the two-contact
# grasp of lrg_grasp2: the grasp force controller squeezes r1 against r23 until it converges. The
# hold objective (the internal forces against sigma_c, as cbl experiment hold reads them) judges
# the lift after it, not this step: on the table the table's reaction is part of the contact
# forces (the lying box reads 0.57-0.67 N of internal-force error after the squeeze, over the
# 0.4 N threshold, and 0.10 N once 1.2 cm up), so `until held` failed most grasps that would lift.
use dexter

run pi_gf|(r1, r23) until converged timeout 5
