# Grasp, hold and lift the towel roll 10 cm (sections 4.5 and 5.2): reach the open hand around the
# roll, close with a guarded move, slide into the grasp, squeeze with the grasp force controller,
# hold the squeeze 0.5 s, transport 10 cm up in its null space while the hold objective stays
# met, then hold 2 s in the air. Run it with the experiment's settings (kappa_gf 60 N/m: the
# 0.25 kg roll needs 2 x 0.6 x N >= 2.45 N, N >= 2 N per side; the default 20 N/m gives 1.2 N;
# and a 0.4 N threshold for the hold, about 11 % of the 3.6 N squeeze):
#   cbl run programs/lift_towel_roll.cbl --settings experiments/hold/towel_roll_settings.json
# A `while held` step fails ("dropped") once `held` has not been low for a settling window.
# The roll stands at (0.5, -0.15) on the table; the grasp leaves r1 about 6.0 cm and r23 5.4 cm
# from its axis at z 0.889 (measured, experiments/hold/README.md); the transport's targets are
# those points 10 cm up.
use dexter
scene "scenes/towel_roll.json"

const open_hand = [0, 0.9, 0.9, 0.9]
# The fingertips' reach with the hand held open (its settings key pi_reach.phi_p: 1.5/s, as the
# guarded move's).
def pi_reach|T(x) =
    phi_p|tau_p(T)^sigma_p(T)(x) <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand)

objective above = phi_p^sigma_p(r1)([0.5666, -0.15, 0.99])
objective around = phi_p^sigma_p(r1)([0.5666, -0.15, 0.89])
objective opposed = phi_fr^sigma_fr(r1, r23)
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)
# The hold objective (eq. 5.8) on the internal part of the contact forces (sigma_fi): once the
# roll is lifted the contacts carry its weight, 1.2 N per side, which the raw sigma_f would count
# as error (it reads 1.73 N held in the air).
objective held = phi_f^sigma_fi(r1, r23)(sigma_c(r1, r23))
objective lifted = phi_p^sigma_p(r1, r23)([0.56, -0.15, 0.989], [0.446, -0.15, 0.989])

run pi_reach|(r1, r2, r3)([0.5666, -0.15, 0.99], [0.4334, -0.175, 0.99], [0.4334, -0.125, 0.99])
    until above timeout 4
run pi_reach|(r1, r2, r3)([0.5666, -0.15, 0.89], [0.4334, -0.175, 0.89], [0.4334, -0.125, 0.89])
    until around timeout 3
run pi_gm|(r1, r2, r3)([0.5466, -0.15, 0.89], [0.4521, -0.168, 0.89], [0.4521, -0.132, 0.89])
    until opposed timeout 4
run pi_sgx|(r1, r23) until grasped timeout 20
run pi_gf|(r1, r23) until held timeout 5
run pi_gf|(r1, r23) while held for 0.5
run pi_trans|(r1, r23)([0.56, -0.15, 0.989], [0.446, -0.15, 0.989]) until lifted while held
    timeout 8
run pi_trans|(r1, r23)([0.56, -0.15, 0.989], [0.446, -0.15, 0.989]) while held for 2
