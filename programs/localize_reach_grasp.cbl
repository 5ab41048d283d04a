# Localize, reach and grasp from vision alone (section 7.1-7.2): track the blob with the head,
# reach with the three fingertips to a plane perpendicular to the object's major axis, at its
# centroid, then slide to a grasp.
use dexter
scene "scenes/towel_roll.json"

objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))

run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
run pi_rmaj3|(r1, r2, r3)(pi / 2) <| pi_pmaj|({r1, r2, r3})(0.0) until converged timeout 10
run pi_sgx|(r1, r23) until converged timeout 20
