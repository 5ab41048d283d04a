# Sensor transforms applied to sensor transforms (eq. 7.2): the arguments' ranges select the
# overload, as resource kinds do for sensors over resources.
use dexter

objective seen = phi_p^sigma_p(r1)(sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)))
def pi_look|C = phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(sigma_cent2(C), sigma_cent2(cam_r)))
run pi_look|cam_l until seen timeout 2
run pi_look|r1 timeout 2  # E: resource-kind sensor sigma_cent2 takes (camera), not r1 (contact) (in the expansion of pi_look)
run phi_p|tau_p(r1)^sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) timeout 2  # W: resource-mismatch effector tau_p(r1) and sensor sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) are over different resources
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(cam_l, cam_r)) timeout 2  # E: sensor-mismatch sigma_tri takes sensor transforms as arguments, not resources
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(sigma_cent2(cam_l), sigma_maj3(cam_l, cam_r))) timeout 2  # E: sensor-mismatch sensor sigma_tri takes sensors that yield (ImagePosition, ImagePosition), not sigma_cent2(cam_l) (ImagePosition), sigma_maj3(cam_l, cam_r) (Displacement)
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(sigma_cent2(cam_l))) timeout 2  # E: sensor-mismatch sensor sigma_tri takes sensors that yield (ImagePosition, ImagePosition), not sigma_cent2(cam_l) (ImagePosition)
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_cent3(sigma_cent2(cam_l), sigma_cent2(cam_r))) timeout 2  # E: sensor-mismatch sigma_cent3 takes resources, not sensor transforms
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(sigma_cent2(cam_x), sigma_cent2(cam_r))) timeout 2  # E: unknown-name unknown resource 'cam_x'
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_tri(sigma_cent2(r1), sigma_cent2(cam_r))) timeout 2  # E: resource-kind sensor sigma_cent2 takes (camera), not r1 (contact)
run phi_f|tau_f(r1)^sigma_f(r1)(sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))) timeout 2  # E: reference-mismatch reference sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) is Position[1] but potential phi_f with sensor sigma_f(r1) expects Force[1]
