# The reach action of S_lrg (instantiation rmaj3_pmaj, section 7.3) as a macro action (section
# 5.5.3): lift the open hand clear of the table to a fixed height above the ready pose (no object
# pose in it), move over the roll at the chosen orientation, then the schema's instantiation
# pi_rmaj3|(r1, r2, r3)(theta) <| pi_pmaj|({r1, r2, r3})(kappa) <| pi_open|right_hand. From the
# ready pose the hand is below the roll's middle and pi_pmaj's nearer end (c +- kappa * maj3) is
# the lower one, which sweeps the roll over; from over the roll it is the upper one.
# cbl/experiments/lrg_process.py binds theta [rad] and kappa through the compiler.
use dexter

# orientation of the contacts' plane about the major axis [rad], theta in [0, pi/2]
const theta = 0.0
# position along the major axis (fraction of the half-axis above the centroid), kappa in [0, 1]
const kappa = 0.4

def pi_raise|G =
    phi_p|tau_p(G)^sigma_p(G)([0.537, -0.25, 1.08], [0.363, -0.275, 1.08], [0.363, -0.225, 1.08])
def pi_over|G(t) =
    pi_rmaj3|G(t)
    <| phi_p|tau_p({G})^sigma_p({G})(sigma_cent3(cam_l, cam_r) + 2.0 * sigma_maj3(cam_l, cam_r))
def pi_reach|G(t, k) = pi_rmaj3|G(t) <| pi_pmaj|({G})(k)

run pi_raise|(r1, r2, r3) <| pi_open|right_hand until converged timeout 8
run pi_over|(r1, r2, r3)(theta) <| pi_open|right_hand until converged timeout 10
run pi_reach|(r1, r2, r3)(theta, kappa) <| pi_open|right_hand until converged timeout 10
