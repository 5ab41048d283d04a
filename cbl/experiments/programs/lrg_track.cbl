# The localize action of S_lrg (schemas/localize_reach_grasp.cbl, eq. 7.14): the head tracks the
# blob until its centroid is centred; the learner reads the context (sigma_cent3, sigma_maj3) once
# this step has converged (section 7.2.3). cbl/experiments/lrg_process.py runs it.
use dexter

objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))

run pi_t|pan_tilt(sigma_cent2(cam_l)) until tracked timeout 5
