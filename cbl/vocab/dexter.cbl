# Dexter, the UMass bimanual humanoid (Appendix C): its resources and the reach controllers that
# name its cameras. Contact 1 of each hand is the finger that opposes the other two (F3 on the
# Barrett hand), so the virtual contact r23 opposes r1.

resource contact l1 l2 l3 r1 r2 r3
contact l23 = {l2, l3}
contact r23 = {r2, r3}
contact left = {l1, l2, l3}
contact right = {r1, r2, r3}
resource gravity grav
resource camera cam_l cam_r
resource head pan_tilt(2)
resource head verge_l(1) verge_r(1)  # each camera's vergence, to centre a blob in both images
resource joints left_arm(7) right_arm(7) left_hand(4) right_hand(4) head(4)

# Resource classes for patterns (section 7.2.1): A actuates a manipulator, C a camera, H the
# joints of an arm or a hand (postures).
set A = {l1, l2, l3, l23, left, r1, r2, r3, r23, right}
set C = {pan_tilt, verge_l, verge_r}
set H = {left_arm, right_arm, left_hand, right_hand}

# ---- reach controllers (section 7.1.2) ----
# Reach to position (eq. 7.8): the nearer of the two points at fraction kappa along the major axis.
def pi_pmaj|G(kappa) =
    phi_p|tau_p(G)^sigma_p(G)(sigma_cent3(cam_l, cam_r) +- kappa * sigma_maj3(cam_l, cam_r))
# Reach to orientation, two contacts (eq. 7.9-7.11): the contacts on a line through their centroid
# whose direction lies on the cone at angle theta around the major axis.
def pi_rmaj2|G(theta) =
    phi_p|tau_p(G)^sigma_p(G)(line(sigma_p({G}), cone(unit(sigma_maj3(cam_l, cam_r)), theta)))
# Reach to orientation, three contacts (eq. 7.12-7.13): the contacts on a plane whose normal lies
# on that cone.
def pi_rmaj3|G(theta) =
    phi_p|tau_p(G)^sigma_p(G)(plane(sigma_p({G}), cone(unit(sigma_maj3(cam_l, cam_r)), theta)))
# The open Barrett hand H (spread 0, each finger motor at 0.7 rad: fingertips about 8.7 cm from
# the hand's axis), the preshape a reach carries as its superior so the hand does not close.
def pi_open|H = phi_k|tau_k(H)^sigma_k(H)([0.0, 0.7, 0.7, 0.7])
# Visual tracking (eq. 7.1): servo the head H to the reference x, e.g. sigma_cent2(cam_l).
def pi_t|H(x) = phi_p|tau_p(H)^sigma_p(H)(x)
