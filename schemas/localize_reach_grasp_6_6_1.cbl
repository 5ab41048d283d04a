# The localize-reach-grasp example of section 6.6.1: four reach and four grasp instantiations,
# sixteen policy instantiations of the one abstract policy of Figure 6.2.
#
# The thesis's reach pi_pr|G(x_o) moves a hand to the object's position plus an orientation
# offset r_side or r_top. cbl has no pi_pr: the offsets are written with the reach controllers
# of section 7.1.2 that the vocabulary has (cbl/vocab/dexter.cbl). The contacts' line is held
# perpendicular to the major axis by pi_rmaj2 (theta = pi / 2), and pi_pmaj places the hand at
# kappa along the major axis: kappa 0 is the side of the object (its centroid), kappa 1 its top
# (the end of the major axis). Each hand reaches with its opposition r1 against r23 (l1 against
# l23); its grasps are the sliding grasp pi_sgx (eq. 4.31) with two (a virtual contact) or three
# contacts, as in the thesis.
use dexter

# Figure 6.2: LOCALIZE (bit 0), REACH (bit 1), GRASP (bit 2).
class localize = phi_p|tau_p(C*)^sigma_p(C*)(_)
# eq. 6.24, R_r: reach controllers, an orientation reach subject to a position reach.
class reach = phi_p|tau_p(A*)^sigma_p(A*)(_) <| phi_p|tau_p(A*)^sigma_p(A*)(_)
# eq. 6.25, R_g = pi_sgx|Xi*^Xi*: the sliding grasp controllers.
class grasp = pi_sgx|A*^Xi*

objective localized = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
objective grasped_l2 = phi_fr^sigma_fr(l1, l23) & phi_mr^sigma_mr(l1, l23)
objective grasped_l3 = phi_fr^sigma_fr(l1, l2, l3) & phi_mr^sigma_mr(l1, l2, l3)
objective grasped_r2 = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)
objective grasped_r3 = phi_fr^sigma_fr(r1, r2, r3) & phi_mr^sigma_mr(r1, r2, r3)

schema S_lrg_example {
    classes localize, reach, grasp
    policy 000 -> localize, 001 -> reach, 011 -> grasp
    absorbing 111
    # The localize controller recovers the context: the object's location and shape.
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05, major = sigma_maj3(cam_l, cam_r) scale 0.05
    graded grasp 0.002
    localize <- pi_t|pan_tilt(sigma_cent2(cam_l)) until localized timeout 5
    reach <- left_side: pi_rmaj2|(l1, l23)(pi / 2) <| pi_pmaj|({l1, l23})(0) until converged timeout 10
    reach <- right_side: pi_rmaj2|(r1, r23)(pi / 2) <| pi_pmaj|({r1, r23})(0) until converged timeout 10
    reach <- left_top: pi_rmaj2|(l1, l23)(pi / 2) <| pi_pmaj|({l1, l23})(1) until converged timeout 10
    reach <- right_top: pi_rmaj2|(r1, r23)(pi / 2) <| pi_pmaj|({r1, r23})(1) until converged timeout 10
    grasp <- pi_sgx|(l1, l23) until grasped_l2 timeout 20
    grasp <- pi_sgx|(l1, l2, l3) until grasped_l3 timeout 20
    grasp <- pi_sgx|(r1, r23) until grasped_r2 timeout 20
    grasp <- pi_sgx|(r1, r2, r3) until grasped_r3 timeout 20
}
