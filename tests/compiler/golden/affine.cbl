# Points follow the affine rules: point - point = displacement, point + displacement = point,
# scalar * displacement is a displacement; a combination of points is a point when its weights add to 1.
use dexter
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) + sigma_p(r3))  # E: type is not a Position: it is a sum of points
run phi_p|tau_p(r1)^sigma_p(r1)(0.5 * sigma_p(r2))  # E: type is not a Position: it is a scaled point
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) - sigma_p(r3))  # E: reference-mismatch is Displacement[1]
run phi_p|tau_p(r1)^sigma_p(r1)(norm(sigma_p(r2)) * sigma_p(r3))  # E: type add up to a non-constant amount
run phi_p|tau_p(r1)^sigma_p(r1)(0.5 * (sigma_p(r2) + sigma_p(r3)))
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) / 2 + sigma_p(r3) / 2)
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) + 0.5 * (sigma_p(r3) - sigma_p(r2)))
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) + [0, 0, 0.1])
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) + 2 * ([0.5, 0, 0.3] - sigma_p(r2)))
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r2) + 0.5 * ([0.5, 0, 0.3] - sigma_p(r2)))
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_cent3(cam_l, cam_r) + 0.4 * sigma_maj3(cam_l, cam_r))
