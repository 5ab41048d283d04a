# One trial of `cbl experiment grasp` (section 4.5; cbl/experiments/grasp_trial.py binds the
# constants to the start pose its set-up solves from where the object stands, and `fingers` to
# the grasp's contacts: r1 against the virtual finger r23 for two contacts, r1, r2, r3 for
# three). The open hand's fingertip reach via the untilted drawn-back pose (a step the set-up
# keeps only for side starts tilted under -0.3 rad) to the drawn-back pose, the reach in to the
# start pose, each fingertip's guarded move toward the object (eq. 5.13, its targets inside the
# object, so it ends on its time limit, a stall, or every tip pressing kappa_gm), then the sliding
# grasp (eq. 4.31) until the force and moment residuals hold, while every virtual finger touches.
# The reach moves the arm only: the open hand posture is its superior (tau_k's task null space
# leaves the fingers still).
use dexter

# the contacts of the grasp
set fingers = {r1, r23}
# the open hand: spread and the three flexions [rad]
const hand = [0.0, 0.9, 0.9, 0.9]
# fingertip targets [m] of r3, r2, r1 (the order the set-up lists them), values bound per trial
const via_r3 = [0.4496, -0.2585, 0.9036]
const via_r2 = [0.4308, -0.2605, 0.8573]
const via_r1 = [0.5883, -0.2439, 0.8195]
const away_r3 = [0.4496, -0.2585, 0.9036]
const away_r2 = [0.4308, -0.2605, 0.8573]
const away_r1 = [0.5883, -0.2439, 0.8195]
const start_r3 = [0.4391, -0.159, 0.9036]
const start_r2 = [0.4203, -0.161, 0.8573]
const start_r1 = [0.5778, -0.1444, 0.8195]
# guarded-move targets of r1, r2, r3, inside the object
const gm_r1 = [0.5549, -0.1461, 0.8195]
const gm_r2 = [0.4455, -0.1575, 0.8573]
const gm_r3 = [0.4456, -0.1581, 0.9036]

objective grasped = phi_fr^sigma_fr(fingers) & phi_mr^sigma_mr(fingers)
# every virtual finger presses at least the experiment's contact threshold [N] (bound to it by
# the set-up), in any direction (phi_fmin reads only the reference's magnitude): a slide that has
# lost a contact pushes the object with the other alone, and ends "dropped" instead
const kappa_touch = 0.15
objective touching = phi_fmin^sigma_f(fingers)(kappa_touch * unit(sigma_c(fingers)))
# the open hand's posture (the reach's superior); "reached" is its low error at the start pose
objective open = phi_k^sigma_k(right_hand)(hand)

# the reach via the untilted drawn-back pose, named so that the set-up can leave it out
def pi_via(x) =
    phi_p|tau_p(r3, r2, r1)^sigma_p(r3, r2, r1)(x)
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(hand)

run pi_via(via_r3, via_r2, via_r1) timeout 3
run phi_p|tau_p(r3, r2, r1)^sigma_p(r3, r2, r1)(away_r3, away_r2, away_r1)
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(hand)
    timeout 3
run phi_p|tau_p(r3, r2, r1)^sigma_p(r3, r2, r1)(start_r3, start_r2, start_r1)
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(hand)
    timeout 3
run pi_gm|(r1, r2, r3)(gm_r1, gm_r2, gm_r3) timeout 2.5
run pi_sgx|fingers until grasped while touching timeout 20
