# The grasp action of S_lrg2 (instantiation close_slide2, the two-contact variant of section 7.3)
# as a macro action: each fingertip closes toward the roll's centroid (target 0.3 of the way there)
# until its load cell reads contact, the arm held by a posture referenced to its own value, then
# the sliding grasp of r1 against r23 (programs/localize_reach_grasp.cbl) until the force and
# moment residuals hold. Its steps are the schema's.
use dexter

objective opposed2 = phi_fr^sigma_fr(r1, r23)
objective grasped2 = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

run pi_gm|(r1, r2, r3)(sigma_p(r1) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r1)),
    sigma_p(r2) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r2)),
    sigma_p(r3) + 0.3 * (sigma_cent3(cam_l, cam_r) - sigma_p(r3)))
    <| phi_k|tau_k(right_arm)^sigma_k(right_arm)(sigma_k(right_arm))
    until opposed2 timeout 6
run pi_sgx|(r1, r23) until grasped2 timeout 20
