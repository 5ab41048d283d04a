# Localize, reach and grasp from vision alone (section 7.1-7.2): track the blob with the head,
# lift the open hand clear of the table, reach the right hand's opposition (r1 against r23) over
# the object perpendicular to its major axis, lower it around the object, close each finger
# until it touches (the arm held still) and slide to a grasp. Needs Barrett's open finger rest
# (fully open is flat; the default hand, and cbl.experiments.start_pose.grasp_params): with the old
# upright rest the open fingertips are 3.2 cm apart and cannot straddle the 10 cm towel roll.
#
# pi_open (cbl/vocab/dexter.cbl) holds the fingers at flexion 0.7 (fingertips about 8.7 cm from
# the hand's axis): as the superior of each reach it takes the hand joints, so tau_p(r1, r23) moves the arm only and the
# hand does not close on the way (the runtime gives subordinates of tau_k the task null space).
# The reach targets c + kappa * maj3, the upper end of the major axis (sigma_maj3 points up),
# rather than eq. 7.8's nearer of c +- kappa * maj3: from the ready pose the hand is below the
# roll's middle, so the symmetric set sends it to the lower end, sweeping the roll over. The lift
# to a fixed height above the ready pose (no object pose in it) keeps the hand from sweeping the
# roll's top on the way over; kappa 2.0 leaves the fingertips 10 cm above the top; kappa 0.4 puts
# them about 6 cm under the top (at 0.3 the knuckles of the level hand touch the rim and move
# the roll 1-4 mm before the close).
#
# The close is the guarded move with the arm held by a posture superior referenced to its own
# value (tau_k's task null space leaves the fingers only): each fingertip closes toward the
# roll's axis point (target 0.3 of the way there, a slow approach) until its own load cell
# reads contact, then holds kappa_gm (0.5 N), so the finger that touches first does not push the
# roll while the others close (the roll's triangulated centroid lies 4-7 mm toward the cameras,
# so r1 touches ~1 cm before r23). Closing with the whole arm pushed the roll 5-6 cm; a
# hand-only posture close squeezed it at 5-6 N and the slide then dragged it ~12 cm.
# The sliding grasp then balances the contacts (a finger-only slide, arm held, stalls with the
# moment residual at 0.009-0.013 N m: it cannot move the contacts' heights; a slide at
# kappa_gm instead of kappa_f stalled too). The contacts are level because sigma_maj3 of the
# standing roll is within about 1 deg of its axis (with the outline's 3.5-5.2 deg lean r1 sat
# 1.2 cm below r23, a 0.01 N m moment residual: 5/10 grasped). No offset compensates the visual
# bias: the per-finger close absorbs the centroid's 4-7 mm along the opposition line.
# Measured, `cbl vision trials -n 10` (seed 0): reached 10/10, grasped 10/10, the roll moved at
# most 0.13 mm, opposition 89.2-90.0 deg, force residual 0.008-0.082, moment residual
# 0.0002-0.0024 N m, 32-41 s wall per run with other simulations sharing the two cores;
# `--seed 1` (ten other positions): grasped 10/10, the roll moved at most 0.12 mm. The same
# runs with the Displacement tolerance at its former 5 mm/s: 5/5 grasped (seed 0, runs 1-5).
use dexter
scene "scenes/towel_roll.json"

def pi_above|G(kappa) =
    phi_p|tau_p(G)^sigma_p(G)(sigma_cent3(cam_l, cam_r) + kappa * sigma_maj3(cam_l, cam_r))

objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
objective opposed = phi_fr^sigma_fr(r1, r23)
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
run phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)([0.537, -0.25, 1.08], [0.363, -0.275, 1.08],
    [0.363, -0.225, 1.08])
    <| pi_open|right_hand
    until converged timeout 8
run pi_rmaj2|(r1, r23)(pi / 2) <| pi_above|({r1, r23})(2.0) <| pi_open|right_hand until converged
    timeout 10
run pi_rmaj2|(r1, r23)(pi / 2) <| pi_above|({r1, r23})(0.4) <| pi_open|right_hand until converged
    timeout 10
run pi_gm|(r1, r2, r3)(sigma_p(r1)
    + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.4 * sigma_maj3(cam_l, cam_r) - sigma_p(r1)),
    sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.4 * sigma_maj3(cam_l, cam_r) - sigma_p(r2)),
    sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.4 * sigma_maj3(cam_l, cam_r) - sigma_p(r3)))
    <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
    until opposed timeout 6
run pi_sgx|(r1, r23) until grasped timeout 20
