# The transport action of S_lrght2 (schemas/localize_reach_grasp.cbl, eq. 7.18), as the lift of
# cbl experiment hold: the contacts' centroid carried in the null space of the grasp force
# controller (eq. 5.9) 1.5 cm up, off the table, not judged by the hold objective (on the table
# its reaction is part of the contact forces), then h up while the hold objective stays met, then
# 2 s holding there. A grasp far from the centre of gravity lets the object turn in the grasp and
# the hold objective drops (section 7.4.2): the step ends dropped and the transport fails. The
# runner binds lift_from to where the centroid of r1 and r23 is when the lift starts
# (cbl/experiments/lrg_process.py).
use dexter

const lift_from = [0.53, -0.07, 0.79]
const h = 0.1  # the lift [m]
const up = [0.0, 0.0, 1.0]

# The transport of eq. 5.9 with the contacts' centroid as its one reference (eq. 7.18).
def pi_carry|G(x) = phi_p|tau_p({G})^sigma_p({G})(x) <| pi_gf|G

objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))
objective clear = phi_p^sigma_p({r1, r23})(lift_from + 0.015 * up)
objective lifted = phi_p^sigma_p({r1, r23})(lift_from + h * up)

run pi_carry|(r1, r23)(lift_from + 0.015 * up) until clear timeout 3
run pi_carry|(r1, r23)(lift_from + h * up) until lifted while held timeout 6
run pi_carry|(r1, r23)(lift_from + h * up) while held for 2
