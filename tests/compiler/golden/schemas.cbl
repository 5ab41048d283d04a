# Golden cases of the schema rules (cbl/compiler/schema_check.py), one broken schema each.
use dexter

class track = phi_p|tau_p(C*)^sigma_p(C*)(_)
class reach = phi_p|tau_p(A*)^sigma_p(A*)(_) <| phi_p|tau_p(A*)^sigma_p(A*)(_)
class grasp = pi_sgx|A*^Xi*
class hold = pi_gf|A*
class anygf = Xi* pi_gf|A* Xi*  # W: class-overlap class hold lies inside class anygf: every member of hold, e.g. phi_f|tau_gf(l1)^sigma_f(l1)(sigma_c(l1)), is also in anygf
objective tracked = phi_p^sigma_p(pan_tilt)(sigma_cent2(cam_l))

# eq. 6.17: an instantiation in another class of the schema.
schema wrong_class {
    classes track, reach, hold
    policy 000 -> track, 001 -> reach, 011 -> hold
    absorbing 111
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
    reach <- pi_gf|(r1, r23)  # E: schema-instance pi_gf|(r1, r23) is in class hold, but is listed as an instantiation of reach
    hold <- pi_gf|(r1, r2, r3)
}

# eq. 6.15: two classes of one schema share a controller.
schema overlapping {
    classes hold, anygf  # E: schema-overlap classes hold and anygf of schema overlapping overlap: both contain phi_f|tau_gf(l1)^sigma_f(l1)(sigma_c(l1))
    policy 00 -> hold, 01 -> anygf
    absorbing 11
    hold <- pi_gf|(r1, r23)
    anygf <- pi_gf|(r1, r2, r3)
}

# States of the wrong width, an unknown class, a class with no instantiation.
schema bad_policy {
    classes track, reach, grasp
    policy 000 -> track,
        0001 -> reach,  # E: schema-state policy state 0001 has 4 bits, but schema bad_policy has 3 classes
        011 -> grip,  # E: schema-policy the policy takes grip in state 011, but grip is not a class (schema bad_policy has track, reach, grasp)
        001 -> grasp  # E: schema-policy the policy takes grasp in state 001, but class grasp has no instantiation
    absorbing 101
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
}

# A reachable state with no entry, an unreachable entry, an absorbing state never reached.
schema no_entry {
    classes track, reach, grasp
    policy 000 -> track, 101 -> reach  # E: schema-policy state 001 is reached from 000 by track (T' sets track's bit), but has no policy entry and is not absorbing
    absorbing 111
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
    reach <- pi_rmaj2|(r1, r23)(pi / 2) <| pi_pmaj|({r1, r23})(0.5)
}

# A class whose bit is already set (the trial never ends); an absorbing state with an entry.
schema loops {
    classes track, reach
    policy 00 -> track,
        01 -> track,  # E: schema-policy the policy takes track in state 01, whose track bit is already set: T' leaves the state unchanged and the trial never ends
        11 -> reach  # E: schema-policy absorbing state 11 has a policy entry (11 -> reach)
    absorbing 11
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
    reach <- pi_rmaj2|(r1, r23)(pi / 2) <| pi_pmaj|({r1, r23})(0.5)
}

# eq. 6.17 with parameters: bound to the middle of their ranges for the test.
schema parameters_bound {
    classes track, hold
    policy 00 -> track, 01 -> hold
    absorbing 11
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
    hold <- pi_rmaj2|(r1, r23)(theta) <| pi_pmaj|({r1, r23})(kappa) with theta in [0, pi / 2], kappa in [0, 1]  # E: schema-instance pi_rmaj2|(r1, r23)(theta) <| pi_pmaj|({r1, r23})(kappa) is in no class of schema parameters_bound (it is in class reach, which the schema does not list), but is listed as an instantiation of hold
}

# Parameter ranges: empty, not a number, unused.
schema bad_ranges {
    classes track, reach
    policy 00 -> track, 01 -> reach
    absorbing 11
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
    reach <- a: pi_rmaj2|(r1, r23)(theta) <| pi_pmaj|({r1, r23})(kappa) with theta in [pi / 2, 0], kappa in [0, 1]  # E: schema-range parameter theta: the range [1.5708, 0] is empty (its lower bound is above its upper bound)
    reach <- b: pi_rmaj2|(r1, r23)(theta) <| pi_pmaj|({r1, r23})(0.5) with theta in [0, sigma_ecc(cam_l, cam_r)]  # E: schema-range the upper bound of theta, sigma_ecc(cam_l, cam_r), is not a number
    reach <- c: pi_rmaj2|(r1, r23)(1) <| pi_pmaj|({r1, r23})(0.5) with theta in [0, 1]  # W: schema-range parameter theta is not used by any step of this instantiation
}

# Context entries: not a sensor transform, an undeclared resource.
schema bad_context {
    classes track
    policy 0 -> track
    absorbing 1
    context bad = phi_p|tau_p(r1)^sigma_p(r1),  # E: schema-context context feature bad is phi_p|tau_p(r1)^sigma_p(r1), not a sensor transform
        eye = sigma_cent3(cam_l, cam_x)  # E: unknown-name unknown resource 'cam_x'
    track <- pi_t|pan_tilt(sigma_cent2(cam_l))
}

# Missing entries: no classes.
schema empty {  # E: schema-structure schema empty lists no classes
}

# A macro action: the close is in no class of the schema, the slide in grasp.
schema macro_ok {
    classes reach, grasp
    policy 00 -> reach, 01 -> grasp
    absorbing 11
    reach <- pi_rmaj2|(r1, r23)(pi / 2) <| pi_pmaj|({r1, r23})(0.5)
    grasp <- close_slide: pi_gm|(r1, r23)(sigma_cent3(cam_l, cam_r), sigma_cent3(cam_l, cam_r)) then pi_sgx|(r1, r23)
    grasp <- slide_close: pi_sgx|(r1, r23) then pi_gm|(r1, r23)(sigma_cent3(cam_l, cam_r), sigma_cent3(cam_l, cam_r))  # E: schema-instance step 2 of this macro action, pi_gm|(r1, r23)(sigma_cent3(cam_l, cam_r), sigma_cent3(cam_l, cam_r)), is in no class of schema macro_ok, but is listed as an instantiation of grasp
}

schema macro_ok {  # E: duplicate schema 'macro_ok' is already declared
}
