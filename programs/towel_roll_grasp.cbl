# Sliding grasp of the towel roll with two virtual fingers (section 4.5, Experiment 1):
# bring the right hand's contacts near the roll, then slide them over its surface until the
# force and moment residuals vanish.
use dexter
scene "scenes/towel_roll.json"

const approach = [0.5, -0.2, 0.15]

objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

run pi_gm|({r1, r2, r3})(approach) until converged timeout 10
run pi_sgx|(r1, r23) until grasped timeout 20
