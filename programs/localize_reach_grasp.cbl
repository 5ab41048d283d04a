# Localize, reach and grasp from vision alone (section 7.1-7.2): track the blob with the head,
# lift the open hand clear of the table, reach the right hand's opposition (r1 against r23) over
# the object perpendicular to its major axis, lower it around the object, close the fingers and
# slide to a grasp. Needs Barrett's open finger rest (fully open is flat; the default hand, and
# cbl.vision.trials.barrett_params): with the old upright rest the open fingertips are 3.2 cm
# apart and cannot straddle the 10 cm towel roll.
#
# pi_open holds the fingers at flexion 0.7 (fingertips about 8.7 cm from the hand's axis): as the
# superior of each reach it takes the hand joints, so tau_p(r1, r23) moves the arm only and the
# hand does not close on the way (the runtime gives subordinates of tau_k the task null space).
# The reach targets c + kappa * maj3, the upper end of the major axis (sigma_maj3 points up),
# rather than eq. 7.8's nearer of c +- kappa * maj3: from the ready pose the hand is below the
# roll's middle, so the symmetric set sends it to the lower end, sweeping the roll over. The lift
# to a fixed height above the ready pose (no object pose in it) keeps the hand from sweeping the
# roll's top on the way over; kappa 2.0 leaves the fingertips 10 cm above the top; kappa 0.3 is
# the lowest the finger knuckles clear the rim. The guarded move closes each fingertip toward the
# roll's axis point (target 0.3 of the way there, a slow approach) until the virtual fingers touch
# in opposition (the force residual holds), then the sliding grasp balances the contacts.
# Measured: r1 touches about 1 cm before r23 (the hand sits ~7 mm off-centre toward r1: the
# triangulated centroid lies toward the cameras), and while r23 closes the arm pushes the roll
# ~5 cm along the opposition line. A hand-only close
# (phi_k|tau_k(right_hand)^sigma_k(right_hand)([0, 1.3, 1.3, 1.3])) leaves the roll in place
# (2-3 mm) but squeezes it at 5-6 N, and the sliding grasp then drags it ~12 cm.
use dexter
scene "scenes/towel_roll.json"

def pi_above|G(kappa) = phi_p|tau_p(G)^sigma_p(G)(sigma_cent3(cam_l, cam_r) + kappa * sigma_maj3(cam_l, cam_r))
def pi_open|H = phi_k|tau_k(H)^sigma_k(H)([0.0, 0.7, 0.7, 0.7])

objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
objective opposed = phi_fr^sigma_fr(r1, r23)
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
run phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)([0.537, -0.25, 1.08], [0.363, -0.275, 1.08], [0.363, -0.225, 1.08]) <| pi_open|right_hand until converged timeout 8
run pi_rmaj2|(r1, r23)(pi / 2) <| pi_above|({r1, r23})(2.0) <| pi_open|right_hand until converged timeout 10
run pi_rmaj2|(r1, r23)(pi / 2) <| pi_above|({r1, r23})(0.3) <| pi_open|right_hand until converged timeout 10
run pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.3 * sigma_maj3(cam_l, cam_r) - sigma_p(r1)), sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.3 * sigma_maj3(cam_l, cam_r) - sigma_p(r2)), sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) + 0.3 * sigma_maj3(cam_l, cam_r) - sigma_p(r3))) until opposed timeout 6
run pi_sgx|(r1, r23) until grasped timeout 20
