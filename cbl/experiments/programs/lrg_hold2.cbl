# The hold action of S_lrght2 (schemas/localize_reach_grasp.cbl, eq. 7.17), after the two-contact
# grasp of lrg_grasp2: the grasp force controller squeezes r1 against r23 until the hold objective
# holds (the internal forces, as cbl experiment hold reads them: once lifted the contacts also
# carry the object's weight, which sigma_c does not ask for).
use dexter

objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))

run pi_gf|(r1, r23) until held timeout 5
