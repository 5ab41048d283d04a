# Grasp, hold and lift the towel roll 10 cm (sections 4.5 and 5.2): a sliding grasp, then the
# grasp force controller, then a transport in the null space of the grasp force controller.
use dexter
scene "scenes/towel_roll.json"

objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)
objective held = phi_f^sigma_f(r1, r23)(sigma_c(r1, r23))

run pi_sgx|(r1, r23) until grasped timeout 20
run pi_gf|(r1, r23) until held timeout 5
run pi_trans|(r1, r23)([0.5, -0.25, 0.25], [0.5, -0.15, 0.25]) until converged timeout 10
