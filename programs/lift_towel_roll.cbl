# Grasp, hold and lift the towel roll 10 cm (sections 4.5 and 5.2): reach the open hand around the
# roll, close with a guarded move, slide into the grasp, squeeze with the grasp force controller,
# then transport in its null space. Run it with the experiment's settings (kappa_gf 60 N/m: the
# 0.25 kg roll needs 2 x 0.6 x N >= 2.45 N, N >= 2 N per side; the default 20 N/m gives 1.2 N):
#   cbl run programs/lift_towel_roll.cbl --settings experiments/hold/towel_roll_settings.json
# The roll stands at (0.5, -0.15) on the table; the grasp leaves r1 about 6.0 cm and r23 5.4 cm
# from its axis at z 0.889 (measured, experiments/hold/README.md); the transport's targets are
# those points 10 cm up.
use dexter
scene "scenes/towel_roll.json"

const open_hand = [0, 0.9, 0.9, 0.9]

objective above = phi_p^sigma_p(r1)([0.5666, -0.15, 0.99])
objective around = phi_p^sigma_p(r1)([0.5666, -0.15, 0.89])
objective opposed = phi_fr^sigma_fr(r1, r23)
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)
# The hold objective (eq. 5.8). Its error includes the roll's weight once it is lifted (1.2 N per
# side: it reads 1.73 N at the end), so it is watched, not waited for; `cbl experiment hold`
# measures its internal part. The thesis runs pi_gf alone before the transport; here the
# transport's superior pi_gf squeezes from the transport's first cycle, because a step of pi_gf
# alone on the roll never ends with success: it stalls (measured: |e| 0.12-0.3 N, the roll's push
# on the table included, and the gradient's load-cell noise crossing the Joint tolerance every
# 0.1 s), and a step that runs for a fixed time and then succeeds does not exist in cbl.
objective held = phi_f^sigma_f(r1, r23)(sigma_c(r1, r23))
objective lifted = phi_p^sigma_p(r1, r23)([0.56, -0.15, 0.989], [0.446, -0.15, 0.989])

run phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)([0.5666, -0.15, 0.99], [0.4334, -0.175, 0.99], [0.4334, -0.125, 0.99]) <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand) until above timeout 4
run phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)([0.5666, -0.15, 0.89], [0.4334, -0.175, 0.89], [0.4334, -0.125, 0.89]) <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand) until around timeout 3
run pi_gm|(r1, r2, r3)([0.5466, -0.15, 0.89], [0.4521, -0.168, 0.89], [0.4521, -0.132, 0.89]) until opposed timeout 4
run pi_sgx|(r1, r23) until grasped timeout 20
run pi_trans|(r1, r23)([0.56, -0.15, 0.989], [0.446, -0.15, 0.989]) until lifted timeout 8
