# The grasp of `cbl experiment hold` (cbl/experiments/hold.py binds the constants to the targets
# its set-up solves from where the object lies): each fingertip's guarded move toward the
# object (eq. 5.13), the sliding grasp (eq. 4.31), then the grasp force controller's squeeze
# (eq. 5.8, reference sigma_c eq. 5.5) until the hold objective is met.
use dexter

# guarded-move targets of r1, r2, r3 [m], 2 cm inside the object (values bound per trial)
const gm_r1 = [0.5466, -0.15, 0.89]
const gm_r2 = [0.4521, -0.168, 0.89]
const gm_r3 = [0.4521, -0.132, 0.89]

objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)
# The hold objective (eq. 5.8) on the internal part of the contact forces (sigma_fi): once the
# object is lifted the contacts carry its weight, which the raw sigma_f would count as error.
objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))

run pi_gm|(r1, r2, r3)(gm_r1, gm_r2, gm_r3) timeout 3
run pi_sgx|(r1, r23) until grasped timeout 8
run pi_gf|(r1, r23) until held timeout 3
