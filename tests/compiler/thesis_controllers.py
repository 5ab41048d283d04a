"""Every controller of Appendix A, Tables 5.5, 5.6 and 5.7 of the thesis, written in cbl with
Dexter's resources (gamma_l, gamma_r of chapter 5 are the hands' virtual contacts left, right;
gamma_g is grav). Each entry: (where in the thesis, cbl text)."""

APPENDIX_A = [
    # Table A.1, chapter 3
    ("A.1 position (eq. 3.13)", "phi_p|tau_p(r1)^sigma_p(r1)([0.55, -0.25, 0.12])"),
    ("A.1 position, two resources", "phi_p|tau_p(l1, l2)^sigma_p(l1, l2)([0.5, 0.2, 0.1], [0.5, 0.25, 0.1])"),
    ("A.1 orientation", "phi_r|tau_r(r1)^sigma_r(r1)([0.0, 0.0, 1.57])"),
    ("A.1 force (eq. 3.20)", "phi_f|tau_f(r1)^sigma_f(r1)([0.0, 0.0, -1.0])"),
    ("A.1 moment", "phi_m|tau_m(r1)^sigma_m(r1)([0.0, 0.0, 0.0])"),
    ("A.1 posture", "phi_k|tau_k(right_arm)^sigma_k(right_arm)"),
    ("eq. 3.28 sensor reference", "phi_p|tau_p(right)^sigma_p(right)(sigma_cent3(cam_l, cam_r))"),
    # Table A.2, chapter 4
    ("A.2 force residual", "phi_fr|tau_fr(r1, r23)^sigma_fr(r1, r23)"),
    ("A.2 moment residual", "phi_mr|tau_mr(r1, r23)^sigma_mr(r1, r23)"),
    ("A.2 grasp pi_g (eq. 4.18)", "pi_g|(r1, r23)"),
    ("A.2 pi_g written out", "phi_mr|tau_mr(r1, r23)^sigma_mr(r1, r23) <| phi_fr|tau_fr(r1, r23)^sigma_fr(r1, r23)"),
    ("A.2 sigma_n reference", "phi_f|tau_f(r1, r23)^sigma_f(r1, r23)(kappa_f * sigma_n(r1, r23))"),
    ("A.2 sliding pi_s (eq. 4.24)", "pi_s|(r1, r23)([0.5, -0.2, 0.1], [0.5, -0.1, 0.1])"),
    ("A.2 sliding with posture (eq. 4.26)", "pi_sq|(r1, r23)^(right_arm)([0.5, -0.2, 0.1], [0.5, -0.1, 0.1])"),
    ("A.2 Cartesian grasp pi_gx (eq. 4.30)", "pi_gx|(r1, r23)"),
    ("A.2 sliding grasp pi_sgx (eq. 4.31)", "pi_sgx|(r1, r23)"),
    ("A.2 sliding grasp, three fingers", "pi_sgx|(r1, r2, r3)"),
    ("A.2 pi_sgx written out", "pi_s|(r1, r23)(pi_gx|(r1, r23))"),
    ("A.2 orientation grasp (eq. 4.40)", "pi_gtheta|(right)^(right, grav)"),
    ("A.2 rotation grasp (eq. 4.41)", "pi_rgtheta|(right)^(right, grav)"),
    ("A.2 virtual contact inline", "phi_fr|tau_fr(r1, {r2, r3})^sigma_fr(r1, {r2, r3})"),
    # Table A.3, chapter 5
    ("A.3 grasp force pi_gf (eq. 5.8)", "pi_gf|(left, right)"),
    ("A.3 pi_gf written out", "phi_f|tau_gf(left, right)^sigma_f(left, right)(sigma_c(left, right))"),
    ("A.3 transport (eq. 5.9)", "pi_trans|(left, right)([0.45, 0.05, 0.40], [0.45, -0.15, 0.40])"),
    ("A.3 guarded move (eq. 5.13)", "pi_gm|(right)([0.5, -0.2, 0.1])"),
    ("A.3 slide to position (eq. 5.14)", "pi_sp|(right)^(right, grav)([0.0, 1.0, 0.0])"),
    # Table A.4, chapter 7
    ("A.4 tracking (eq. 7.1)", "pi_t|pan_tilt(sigma_cent2(cam_l))"),
    ("A.4 tracking written out", "phi_p|tau_p(pan_tilt)^sigma_p(pan_tilt)(sigma_cent2(cam_l))"),
    ("A.4 reach to position (eq. 7.8)", "pi_pmaj|({r1, r2, r3})(0.5)"),
    ("A.4 pi_pmaj written out",
     "phi_p|tau_p({r1, r2, r3})^sigma_p({r1, r2, r3})(sigma_cent3(cam_l, cam_r) +- 0.5 * sigma_maj3(cam_l, cam_r))"),
    ("A.4 reach to orientation, two contacts", "pi_rmaj2|(r1, r23)(pi / 2)"),
    ("A.4 reach to orientation, three contacts", "pi_rmaj3|(r1, r2, r3)(pi / 2)"),
    ("A.4 composite reach (section 7.1.2)", "pi_rmaj3|(r1, r2, r3)(pi / 2) <| pi_pmaj|({r1, r2, r3})(0.5)"),
    # section 5.2 and 6.5 examples
    ("eq. 5.10 posture subject to holding", "phi_k|tau_k(left_arm, right_arm)^sigma_k(left_arm, right_arm) <| pi_gf|(left, right)"),
    ("eq. 5.11 regrasp while holding", "pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right)"),
    ("section 6.5 grasp example 1",
     "phi_r|tau_r(left)^sigma_r(left)(pi_gtheta|(left)^(left, grav)) <| phi_f|tau_gf(left, right)^sigma_f(left, right)(sigma_c(left, right))"),
    ("section 6.5 grasp example 2",
     "phi_p|tau_p(left, right)^sigma_p(left, right)(pi_gx|(left, right)) <| phi_f|tau_f(left, right)^sigma_f(left, right)(kappa_f * sigma_n(left, right))"),
]

TABLE_5_5 = [
    ("5.5 #1 GRASP LEFT/GRAV", "pi_rgtheta|(left)^(left, grav)"),
    ("5.5 #2 GRASP RIGHT/GRAV", "pi_rgtheta|(right)^(right, grav)"),
    ("5.5 #3 GRASP LEFT/RIGHT", "pi_sgx|(left, right)"),
    ("5.5 #4 GRASP RIGHT/LEFT", "pi_sgx|(right, left)"),
    ("5.5 #5 HOLD LEFT/RIGHT", "pi_gf|(left, right)"),
    ("5.5 #6 SLIDE LEFT", "pi_sp|(left)([0.0, -1.0, 0.0])"),
    ("5.5 #7 SLIDE RIGHT", "pi_sp|(right)([0.0, 1.0, 0.0])"),
    ("5.5 #8 REACH RIGHT", "phi_p|tau_p(right)^sigma_p(right)([0.45, -0.15, 0.30])"),
    ("5.5 #9 REACH LEFT", "phi_p|tau_p(left)^sigma_p(left)([0.45, 0.15, 0.30])"),
    ("5.5 #10 REACH OBJECT", "phi_p|tau_p({left, right})^sigma_p({left, right})([0.45, 0.0, 0.35])"),
    ("5.5 #11 GUARDED MOVE LEFT", "pi_gm|(left)([0.45, 0.10, 0.30])"),
    ("5.5 #12 GUARDED MOVE RIGHT", "pi_gm|(right)([0.45, -0.10, 0.30])"),
]

TABLE_5_6 = [  # state bits: objectives (potential, sensor) without effectors
    ("5.6 CONTACT LEFT", "phi_f^sigma_f(left)(kappa_gm * unit(sigma_f(left)))"),
    ("5.6 CONTACT RIGHT", "phi_f^sigma_f(right)(kappa_gm * unit(sigma_f(right)))"),
    ("5.6 GRASP LEFT/RIGHT", "phi_fr^sigma_fr(left, right) & phi_mr^sigma_mr(left, right)"),
    ("5.6 GRASP LEFT/GRAV", "phi_fr^sigma_fr(left, grav) & phi_mr^sigma_mr(left, grav)"),
    ("5.6 GRASP RIGHT/GRAV", "phi_fr^sigma_fr(right, grav) & phi_mr^sigma_mr(right, grav)"),
    ("5.6 LEFT PERPENDICULAR GRAV", "phi_fr^sigma_fr(left)([0.0, -1.0, 0.0])"),
    ("5.6 RIGHT PERPENDICULAR GRAV", "phi_fr^sigma_fr(right)([0.0, 1.0, 0.0])"),
    ("5.6 LEFT POSITION", "phi_p^sigma_p(left)([0.45, 0.15, 0.30])"),
    ("5.6 RIGHT POSITION", "phi_p^sigma_p(right)([0.45, -0.15, 0.30])"),
    ("5.6 OBJECT POSITION", "phi_p^sigma_p({left, right})([0.45, 0.0, 0.35])"),
    ("5.6 LEFT/RIGHT HOLD", "phi_f^sigma_f(left, right)(sigma_c(left, right))"),
]

TABLE_5_7 = [
    ("5.7 step 1", "pi_sp|(right)([0.0, 1.0, 0.0]) <| pi_gf|(left, right)"),
    # The thesis prints "phi_rgtheta{l, r, g}" as the superior of step 2; read as the left rotation grasp.
    ("5.7 step 2", "pi_rgtheta|(right)^(right, grav) <| pi_rgtheta|(left)^(left, grav)"),
    ("5.7 step 3 (macro, first part)", "pi_sgx|(left, right) <| pi_rgtheta|(right)^(right, grav)"),
    ("5.7 step 3 (macro, second part)", "pi_gf|(left, right)"),
    ("5.7 step 4", "pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right)"),
]

ALL = APPENDIX_A + TABLE_5_5 + TABLE_5_6 + TABLE_5_7
