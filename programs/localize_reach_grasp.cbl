# Localize, reach and grasp from vision alone (section 7.1-7.2): track the blob with the head,
# reach the right hand's opposition (r1 against r23) over the object, perpendicular to its major
# axis, lower it around the object, close with a guarded move and slide to a grasp.
# The reach targets c + kappa * maj3, the upper end of the major axis (sigma_maj3 points up),
# rather than eq. 7.8's nearer of c +- kappa * maj3: from the ready pose the hand is below the
# roll's middle, so the symmetric set sends it to the lower end, sweeping the roll over. The
# pre-grasp (kappa 1.1) leaves the open fingertips 1 cm above the top; kappa 0.3 straddles it.
use dexter
scene "scenes/towel_roll.json"

def pi_above|G(kappa) = phi_p|tau_p(G)^sigma_p(G)(sigma_cent3(cam_l, cam_r) + kappa * sigma_maj3(cam_l, cam_r))

objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
run pi_above|({r1, r23})(1.1) until converged timeout 12
run pi_rmaj2|(r1, r23)(pi / 2) <| pi_above|({r1, r23})(0.3) until converged timeout 10
run pi_gm|(r1, r23)(sigma_cent3(cam_l, cam_r) + 0.3 * sigma_maj3(cam_l, cam_r), sigma_cent3(cam_l, cam_r) + 0.3 * sigma_maj3(cam_l, cam_r)) until converged timeout 10
run pi_sgx|(r1, r23) until grasped timeout 20
