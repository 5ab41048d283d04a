# Visual tracking in both images: pan and tilt centre the blob in the left image (eq. 7.1), and
# the right camera's vergence, subject to them, centres it in the right image (verge_r is one of
# Dexter's head resources).
use dexter
scene "scenes/towel_roll.json"

objective tracked_l = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))
objective tracked_r = phi_p^sigma_p(verge_r)(sigma_cent2(cam_r))

run pi_t|verge_r(sigma_cent2(cam_r)) <| pi_t|pan_tilt(sigma_cent2(cam_l))
    until tracked_l & tracked_r timeout 5
