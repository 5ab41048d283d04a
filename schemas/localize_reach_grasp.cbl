# Classes of controllers of the localize-reach-grasp(-hold-transport) schema (section 7.2.1,
# eq. 7.14-7.18), as regular expressions over the canonical expanded token sequence. They are
# disjoint, as eq. 6.15 requires; `cbl check` warns if an edit makes two of them overlap.
use dexter

# eq. 7.14: position controllers that actuate the camera head.
class track = phi_p|tau_p(C*)^sigma_p(C*)(_)
# eq. 7.15: position controllers on manipulator resources, possibly subject to one another
# (pi_rmaj3 <| pi_pmaj). `_` is exactly one reference, so a transport is not a reach. cbl admits
# a posture of the hand or arm as the highest priority (the preshape the reach carries: the open
# hand of programs/localize_reach_grasp.cbl).
class reach = (phi_p|tau_p(A*)^sigma_p(A*)(_) <| )* phi_p|tau_p(A*)^sigma_p(A*)(_) ( <| phi_k|tau_k(H*)^sigma_k(H*)(_))?
# The guarded move that closes the fingers on the object (eq. 5.13), the arm possibly held by a
# posture. Not one of section 7.2's classes (Dexter's grasp step began from the reach); cbl's
# programs close before they slide. Under a posture the guarded move's expansion is grouped,
# "( ... ) <| phi_k...": the two Xi are its brackets (a pattern's spaced "(" is a group).
class close = pi_gm|A*(_) | Xi pi_gm|A*(_) Xi <| phi_k|tau_k(H*)^sigma_k(H*)(_)
# eq. 7.16: controllers referenced to a grasp. The thesis's pi_g is written here as the three
# grasp controllers of chapter 4, whose effector transforms differ (tau_mr, tau_mrx, tau_mrr).
class grasp = Xi* ( pi_g|A*^Xi* | pi_sgx|A*^Xi* | pi_rgtheta|A*^Xi* ) Xi*
# eq. 7.17: the grasp force controller.
class hold = pi_gf|A*
# eq. 7.18: a position controller subject to the grasp force controller.
class transport = phi_p|tau_p(A*)^sigma_p(A*)(_) <| pi_gf|A*

# ---- the schemas of section 7.2.2 ----------------------------------------------------------------
# The steps are those of programs/localize_reach_grasp.cbl with the right hand's three contacts
# (section 7.3: one hand, a three-contact opposition space): the open hand rides as the reach's
# superior, the grasp is a macro action (section 5.5.3) that closes the fingers (the arm held by a
# posture) and then slides to a grasp; the close is in class close, which neither schema lists,
# so the grasp's bit is the slide's.
objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
objective opposed3 = phi_fr^sigma_fr(r1, r2, r3)
objective grasped3 = phi_fr^sigma_fr(r1, r2, r3) & phi_mr^sigma_mr(r1, r2, r3)
objective opposed2 = phi_fr^sigma_fr(r1, r23)
objective grasped2 = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

# S_lrg (eq. 7.25): localize, reach, grasp. pi'_lrg is eq. 7.22, T' the default of eq. 7.24.
schema S_lrg {
    classes track, reach, grasp  # R_lrg in bit order (eq. 7.21): track is bit 0
    policy 000 -> track, 001 -> reach, 011 -> grasp
    absorbing 111
    # Read once the track has converged (section 7.2.3); a difference of 5 cm counts as 1.
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05
    context major = sigma_maj3(cam_l, cam_r) scale 0.05
    # The grasp's outcome is 1 / (1 + e / e0) of its moment residual e [N m]; the robot process
    # (cbl/experiments/lrg_process.py) says which: by default the residual where the close left
    # the contacts, as the grasp controller meets them (Fig. 7.3's figure).
    graded grasp 0.002
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    # The reach of section 7.3: orientation theta about the major axis, position kappa along it.
    reach <- rmaj3_pmaj: pi_rmaj3|(r1, r2, r3)(theta)
        <| pi_pmaj|({r1, r2, r3})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed3 timeout 6 then pi_sgx|(r1, r2, r3) until grasped3 timeout 20
}

# S_lrg2: S_lrg with two contacts, r1 against r23 (the opposition of programs/localize_reach_grasp.cbl),
# the variant section 7.3 is run with when three-contact grasps cannot succeed in the simulation.
# theta turns the line r1-r23 about the major axis (eq. 7.9): pi / 2 is perpendicular to it.
schema S_lrg2 {
    classes track, reach, grasp  # R_lrg in bit order (eq. 7.21): track is bit 0
    policy 000 -> track, 001 -> reach, 011 -> grasp
    absorbing 111
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05
    context major = sigma_maj3(cam_l, cam_r) scale 0.05
    graded grasp 0.002
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    reach <- rmaj2_pmaj: pi_rmaj2|(r1, r23)(theta)
        <| pi_pmaj|({r1, r23})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide2:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed2 timeout 6 then pi_sgx|(r1, r23) until grasped2 timeout 20
}

# S_lrg23 (chapter 8): the right hand may reach and grasp with two contacts (r1 against r23) or
# three (r1, r2, r3), the instantiations of S_lrg2 and S_lrg together, so that how the learner
# explores decides which grasp types it finds (greedy, random or curiosity, eq. 8.1).
schema S_lrg23 {
    classes track, reach, grasp  # R_lrg in bit order (eq. 7.21): track is bit 0
    policy 000 -> track, 001 -> reach, 011 -> grasp
    absorbing 111
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05
    context major = sigma_maj3(cam_l, cam_r) scale 0.05
    graded grasp 0.002
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    reach <- rmaj2_pmaj: pi_rmaj2|(r1, r23)(theta)
        <| pi_pmaj|({r1, r23})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    reach <- rmaj3_pmaj: pi_rmaj3|(r1, r2, r3)(theta)
        <| pi_pmaj|({r1, r2, r3})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide2:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed2 timeout 6 then pi_sgx|(r1, r23) until grasped2 timeout 20
    grasp <- close_slide:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed3 timeout 6 then pi_sgx|(r1, r2, r3) until grasped3 timeout 20
}

# S_lrght (eq. 7.26): localize, reach, grasp, hold and transport. pi'_lrght is eq. 7.23; the same
# T' requires the grasp force controller to stay converged while the object is lifted.
schema S_lrght {
    classes track, reach, grasp, hold, transport  # R_lrg in bit order (eq. 7.21)
    policy 00000 -> track, 00001 -> reach, 00011 -> grasp, 00111 -> hold, 01111 -> transport
    absorbing 11111
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05
    context major = sigma_maj3(cam_l, cam_r) scale 0.05
    graded grasp 0.002
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    reach <- rmaj3_pmaj: pi_rmaj3|(r1, r2, r3)(theta)
        <| pi_pmaj|({r1, r2, r3})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed3 timeout 6 then pi_sgx|(r1, r2, r3) until grasped3 timeout 20
    # eq. 7.17: squeeze with the grasp force controller.
    hold <- pi_gf|(r1, r2, r3) until converged timeout 5
    # eq. 7.18: carry the hand's contacts to a fixed point at height h [m] (world frame) with the
    # grasp force controller superior. The point is a constant: a reference read from the hand or
    # the object would move with them as they are lifted.
    transport <- lift: phi_p|tau_p(right)^sigma_p(right)([0.45, -0.25, h]) <| pi_gf|(r1, r2, r3)
        until converged timeout 10 with h in [1.1, 1.3]
}

# S_lrght2 (section 7.4.2): S_lrght with two contacts, r1 against r23, as the thesis ran it on the
# cracker box ("two-fingered reaches and grasps"), with the elevation of the major axis in the
# context so that what is learned of the box lying is kept apart from the box standing (a
# difference of 0.35 rad, 20 deg, counts as 1). No class is graded: success is the lift, every
# action's outcome 1 or 0 by T' (Fig. 7.9's "probability of a successful lift"). Graded by the
# moment residual as S_lrg is (e0 0.002 N m, the roll's), the box's two-contact grasps, at
# 0.02-0.08 N m where the close leaves them, would score 0.02-0.09 even when the box is lifted. The hold and the lift are the templates
# cbl/experiments/programs/lrg_hold2.cbl and lrg_lift2.cbl; the runner binds lift_from to where
# the contacts' centroid is when the lift starts.
objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))
const lift_from = [0.53, -0.07, 0.79]
const up = [0.0, 0.0, 1.0]
# The transport of eq. 5.9 toward x for the contacts' centroid (eq. 7.18), each contact moved by
# the centroid's error so that the pair translates without turning (lrg_lift2.cbl says why).
def pi_lift(x) =
    pi_trans|(r1, r23)(sigma_p(r1) + (x - sigma_p({r1, r23})),
    sigma_p(r23) + (x - sigma_p({r1, r23})))

schema S_lrght2 {
    classes track, reach, grasp, hold, transport  # R_lrg in bit order (eq. 7.21)
    policy 00000 -> track, 00001 -> reach, 00011 -> grasp, 00111 -> hold, 01111 -> transport
    absorbing 11111
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05
    context major = sigma_maj3(cam_l, cam_r) scale 0.05
    context elevation = sigma_phi(cam_l, cam_r) scale 0.35
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    reach <- rmaj2_pmaj: pi_rmaj2|(r1, r23)(theta)
        <| pi_pmaj|({r1, r23})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide2:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed2 timeout 6 then pi_sgx|(r1, r23) until grasped2 timeout 20
    hold <- squeeze2: pi_gf|(r1, r23) for 1
    transport <- lift2: pi_lift(lift_from + 0.015 * up) until converged timeout 3
        then pi_lift(lift_from + 0.015 * up) for 0.5 then pi_lift(lift_from + h * up)
        until converged while held timeout 6 then pi_lift(lift_from + h * up) while held for 2
        with h in [0.08, 0.12]
}

# S_lrgecc (section 7.4.1): S_lrg with the position-only reach beside the position-and-
# orientation one, and the blob's eccentricity in the context (|maj3| / |min3|; a difference of
# 0.25 counts as 1), so that the learner can find that a round object needs no orientation and
# an eccentric one does. The three-contact grasp is the one instantiation of grasp, as in the
# thesis; the position-only reach is cbl/experiments/programs/lrg_reachpos3.cbl.
schema S_lrgecc {
    classes track, reach, grasp  # R_lrg in bit order (eq. 7.21): track is bit 0
    policy 000 -> track, 001 -> reach, 011 -> grasp
    absorbing 111
    context centroid = sigma_cent3(cam_l, cam_r) scale 0.05
    context eccentricity = sigma_ecc(cam_l, cam_r) scale 0.25
    graded grasp 0.002
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    reach <- pmaj3: pi_pmaj|({r1, r2, r3})(kappa) <| pi_open|right_hand until converged timeout 10
        with kappa in [0, 1]
    reach <- rmaj3_pmaj: pi_rmaj3|(r1, r2, r3)(theta)
        <| pi_pmaj|({r1, r2, r3})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed3 timeout 6 then pi_sgx|(r1, r2, r3) until grasped3 timeout 20
}

# S_lrght2g (section 7.5): S_lrght2 conditioned on the coarse features alone, (sigma_ecc,
# sigma_len, sigma_phi), Euclidean, each scaled by its range over the object library (the
# largest minus the smallest mean the survey measured: experiments/generalization/plan.json),
# so that what is learned on five training objects carries to objects near them in that space.
schema S_lrght2g {
    classes track, reach, grasp, hold, transport  # R_lrg in bit order (eq. 7.21)
    policy 00000 -> track, 00001 -> reach, 00011 -> grasp, 00111 -> hold, 01111 -> transport
    absorbing 11111
    context eccentricity = sigma_ecc(cam_l, cam_r) scale 2.883
    context length = sigma_len(cam_l, cam_r) scale 0.255
    context elevation = sigma_phi(cam_l, cam_r) scale 1.571
    track <- pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
    reach <- rmaj2_pmaj: pi_rmaj2|(r1, r23)(theta)
        <| pi_pmaj|({r1, r23})(kappa)
        <| pi_open|right_hand
        until converged timeout 10 with theta in [0, pi / 2], kappa in [0, 1]
    grasp <- close_slide2:
        pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
        sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
        sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
        <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
        until opposed2 timeout 6 then pi_sgx|(r1, r23) until grasped2 timeout 20
    hold <- squeeze2: pi_gf|(r1, r23) for 1
    transport <- lift2: pi_lift(lift_from + 0.015 * up) until converged timeout 3
        then pi_lift(lift_from + 0.015 * up) for 0.5 then pi_lift(lift_from + h * up)
        until converged while held timeout 6 then pi_lift(lift_from + h * up) while held for 2
        with h in [0.08, 0.12]
}
