# The position-only reach of section 7.4.1 (instantiation pmaj3 of S_lrgecc) as a macro action
# (section 5.5.3): lift the open hand clear of the table to a fixed height above the ready pose,
# move the contacts' centroid 20 cm above the object's, then the schema's instantiation
# pi_pmaj|({r1, r2, r3})(kappa) <| pi_open|right_hand, which leaves the hand's orientation to
# "the closest orientation that reaches the desired position" (the thesis). Unlike lrg_reach3, no
# step names an orientation, and the hand comes down from above: a round object's major axis
# points anywhere (its direction is noise), and lrg_reach3's approach past the end of the axis
# pushed the 16 cm ball 31 cm across the table. cbl/experiments/lrg_process.py binds kappa
# through the compiler.
use dexter

# position along the major axis (fraction of the half-axis above the centroid), kappa in [0, 1]
const kappa = 0.4
const above = [0.0, 0.0, 0.2]

def pi_raise|G =
    phi_p|tau_p(G)^sigma_p(G)([0.537, -0.25, 1.08], [0.363, -0.275, 1.08], [0.363, -0.225, 1.08])
def pi_over|G = phi_p|tau_p({G})^sigma_p({G})(sigma_cent3(cam_l, cam_r) + above)

run pi_raise|(r1, r2, r3) <| pi_open|right_hand until converged timeout 8
run pi_over|(r1, r2, r3) <| pi_open|right_hand until converged timeout 10
run pi_pmaj|({r1, r2, r3})(kappa) <| pi_open|right_hand until converged timeout 10
