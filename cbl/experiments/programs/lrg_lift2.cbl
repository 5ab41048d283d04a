# The transport action of S_lrght2 (schemas/localize_reach_grasp.cbl, eq. 7.18), as the lift of
# cbl experiment hold: both contacts translated in the null space of the grasp force controller
# (eq. 5.9) 1.5 cm up, off the table, not judged by the hold objective (on the table its reaction
# is part of the contact forces), 0.5 s there while the squeeze settles without the table, then
# h up while the hold objective stays met, then 2 s holding there. Without the 0.5 s the light
# grocery_20 (0.12 kg) started the lift with its squeeze 0.73 N off, settling over 0.42 s, longer
# than the hold objective's settling window: dropped in 4 of 4 sweep trials at kappa 0.6 and 0.9
# (seed 1), lifted in 4 of 4 with it; the standing box's 4 trials at kappa 0.5 and 0.7 ended as
# without it. A grasp far from the centre of gravity lets the object turn in the grasp and the hold
# objective drops (section 7.4.2): the step ends dropped and the transport fails. The runner binds
# lift_from to where the centroid of r1 and r23 is when the lift starts
# (cbl/experiments/lrg_process.py).
use dexter

const lift_from = [0.53, -0.07, 0.79]
const h = 0.1  # the lift [m]
const up = [0.0, 0.0, 1.0]

# The transport of eq. 5.9 toward x for the contacts' centroid (eq. 7.18), each contact moved by
# the centroid's error, so the pair translates without turning. Carried by the centroid alone,
# the null space's free turn of the pair tilted the standing box 4-5 deg in the grasp and its
# centre of gravity, 10 cm under the contacts, swung out: the contacts then resisted its moment,
# and the hold objective read 0.5-0.8 N with the box lifted 10 cm in the hand (measured, seed 1,
# kappa 0.5 and 0.7: the lift ended dropped at 2-5 cm). Translated, the standing box reads at
# most 0.30 N and the lying box grasped at its centre 0.30 N; grasped 4 or 8 cm from its centre
# it still turns about the contact line and reads 0.9-2.2 N.
def pi_lift(x) =
    pi_trans|(r1, r23)(sigma_p(r1) + (x - sigma_p({r1, r23})),
    sigma_p(r23) + (x - sigma_p({r1, r23})))

objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))
objective clear = phi_p^sigma_p({r1, r23})(lift_from + 0.015 * up)
objective lifted = phi_p^sigma_p({r1, r23})(lift_from + h * up)

run pi_lift(lift_from + 0.015 * up) until clear timeout 3
run pi_lift(lift_from + 0.015 * up) for 0.5
run pi_lift(lift_from + h * up) until lifted while held timeout 6
run pi_lift(lift_from + h * up) while held for 2
