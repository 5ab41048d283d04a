# The lift of `cbl experiment hold` (cbl/experiments/hold.py binds the constants to the grasped
# contacts' positions raised): the transport in the null space of the grasp force controller
# (eq. 5.9) 1.5 cm up, off the table, then on to 10 cm up while the hold objective stays met,
# then 2 s holding there. The first transport is not judged by the hold objective: on the table
# the table's reaction is part of the contact forces (the lying box's internal-force error reads
# 0.57-0.67 N after the squeeze, 0.10 N once it is 1.2 cm up).
use dexter

# r1 and r23 1.5 cm up (clear) and 10 cm up (lift) [m] (values bound per trial)
const clear_r1 = [0.56, -0.15, 0.904]
const clear_r23 = [0.446, -0.15, 0.904]
const lift_r1 = [0.56, -0.15, 0.989]
const lift_r23 = [0.446, -0.15, 0.989]

objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))
objective clear = phi_p^sigma_p(r1, r23)(clear_r1, clear_r23)
objective lifted = phi_p^sigma_p(r1, r23)(lift_r1, lift_r23)

run pi_trans|(r1, r23)(clear_r1, clear_r23) until clear timeout 3
run pi_trans|(r1, r23)(lift_r1, lift_r23) until lifted while held timeout 6
run pi_trans|(r1, r23)(lift_r1, lift_r23) while held for 2
