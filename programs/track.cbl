# Visual tracking (eq. 7.1): turn the pan-tilt head until the towel roll's blob centroid is at
# the centre of the left image.
use dexter
scene "../scenes/towel_roll.json"

objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))

run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
