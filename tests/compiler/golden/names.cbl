# Unknown names get a located error and a "did you mean" from names in scope.
use dexter
run phi_p|tau_p(rr1)^sigma_p(r1)([0.5, 0.0, 0.1])  # E: unknown-name unknown resource 'rr1'
run phi_q|tau_p(r1)^sigma_p(r1)  # E: unknown-name unknown potential 'phi_q'
run phi_p|tau_q(r1)^sigma_p(r1)  # E: unknown-name unknown effector transform 'tau_q'
run pi_sgxx|(r1, r23)  # E: unknown-name unknown defined controller 'pi_sgxx'
run phi_p|tau_p(r1)^sigma_p(r1)(x_tpo)  # E: unknown-name unknown name 'x_tpo'
const k = 2.0
const k = 3.0  # E: duplicate 'k' is already declared
use dexterr  # E: unknown-name unknown vocabulary 'dexterr'
