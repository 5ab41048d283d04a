# Sliding grasp of the towel roll with two virtual fingers (section 4.5, Experiment 1): reach the
# open hand above the roll and lower it around it (the hand posture is the reach's superior, so
# only the arm moves), close with a guarded move, then slide the contacts over the roll's surface
# until the force and moment residuals vanish. The roll stands at (0.5, -0.15) on the table; the
# open fingertips straddle it 6.7 cm from its axis, F3 (r1) on the far side. The guarded move aims
# each tip 2 cm toward the axis, 1.3 cm inside the surface (at 1 cm the servo's sag left the tips
# short of the roll and the step timed out without a contact).
use dexter
scene "scenes/towel_roll.json"

const open_hand = [0, 0.9, 0.9, 0.9]

# Watched, not run: F3's tip is still at the reach target (the reach itself keeps a small joint
# rate against the finger servos' sag), the virtual fingers touch in opposition, the grasp.
objective above = phi_p^sigma_p(r1)([0.5666, -0.15, 0.99])
objective around = phi_p^sigma_p(r1)([0.5666, -0.15, 0.89])
objective opposed = phi_fr^sigma_fr(r1, r23)
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

run phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)([0.5666, -0.15, 0.99], [0.4334, -0.175, 0.99],
    [0.4334, -0.125, 0.99])
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand)
    until above timeout 4
run phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)([0.5666, -0.15, 0.89], [0.4334, -0.175, 0.89],
    [0.4334, -0.125, 0.89])
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand)
    until around timeout 3
run pi_gm|(r1, r2, r3)([0.5466, -0.15, 0.89], [0.4521, -0.168, 0.89], [0.4521, -0.132, 0.89])
    until opposed timeout 4
run pi_sgx|(r1, r23) until grasped timeout 20
