# The reach action of S_lrg2 (instantiation rmaj2_pmaj, the two-contact variant of section 7.3) as
# a macro action (section 5.5.3): lift the open hand clear of the table to a fixed height above the
# ready pose, move over the roll at the chosen orientation, then the schema's instantiation
# pi_rmaj2|(r1, r23)(theta) <| pi_pmaj|({r1, r23})(kappa) <| pi_open|right_hand, the opposition of
# programs/localize_reach_grasp.cbl (r1 against r23). theta is the angle of the line r1-r23 about
# the major axis (eq. 7.9): pi/2 is perpendicular to it. From over the roll pi_pmaj's nearer end
# (c +- kappa * maj3) is the upper one. cbl/experiments/lrg_process.py binds theta [rad] and kappa
# through the compiler.
use dexter

# orientation of the opposition line to the major axis [rad], theta in [0, pi/2]
const theta = 1.5707963267948966
# position along the major axis (fraction of the half-axis above the centroid), kappa in [0, 1]
const kappa = 0.4

def pi_raise|G =
    phi_p|tau_p(G)^sigma_p(G)([0.537, -0.25, 1.08], [0.363, -0.275, 1.08], [0.363, -0.225, 1.08])
def pi_over|G(t) =
    pi_rmaj2|G(t)
    <| phi_p|tau_p({G})^sigma_p({G})(sigma_cent3(cam_l, cam_r) + 2.0 * sigma_maj3(cam_l, cam_r))
def pi_reach|G(t, k) = pi_rmaj2|G(t) <| pi_pmaj|({G})(k)

run pi_raise|(r1, r2, r3) <| pi_open|right_hand until converged timeout 8
run pi_over|(r1, r23)(theta) <| pi_open|right_hand until converged timeout 10
run pi_reach|(r1, r23)(theta, kappa) <| pi_open|right_hand until converged timeout 10
