# A set declared in a program names a list of resources: in a resource list it stands for its
# members in order (experiments bind it to choose the contacts of one program).
use dexter

set fingers = {r1, r23}
set three = {r1, r2, r3}
set cams = {cam_l, cam_r}
set odd = {r1, r9}  # E: unknown-name unknown resource 'r9'
objective grasped = phi_fr^sigma_fr(fingers) & phi_mr^sigma_mr(fingers)
run pi_sgx|fingers until grasped timeout 20
# a set in the sensor of an objective's reference, the objective named by a step
objective touching = phi_fmin^sigma_f(fingers)(0.15 * unit(sigma_c(fingers)))
run pi_sgx|fingers until grasped while touching timeout 20
objective bad_touch = phi_fmin^sigma_f(fingers)(0.15 * unit(sigma_c(three)))  # E: reference-mismatch reference 0.15 * unit(sigma_c(r1, r2, r3)) is 3 x 3 numbers
run pi_gm|three(sigma_p(three)) timeout 2
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_cent3(cams)) timeout 2
run phi_p|tau_p(fingers)^sigma_p(fingers)(sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r))) timeout 2  # E: reference-mismatch reference sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) is Position[1] but potential phi_p with sensor sigma_p(r1, r23) expects Position[2]
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_cent3(fingers)) timeout 2  # E: resource-kind sensor sigma_cent3 takes (camera, camera), not r1 (contact), r23 (contact)
run pi_sgx|cams timeout 2  # E: resource-kind sensor sigma_p takes (contact+) or (head), not cam_l (camera), cam_r (camera) (in the expansion of pi_sgx -> pi_s)
