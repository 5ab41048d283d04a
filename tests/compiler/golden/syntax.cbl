# Syntax errors: one located diagnostic per broken statement, with expected tokens.
use dexter
run phi_p|sigma_p(r1)^tau_p(r1)  # E: wrong-category found sensor transform sigma_p
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2]  # E: unbalanced '(' is never closed
run phi_p|tau_p(r1)^sigma_p(r1)) # E: unbalanced closes a bracket that was never opened
run phi_p|tau_p(r1)^sigma_p(r1) < pi_gf|(left, right)  # E: syntax unexpected '<'
const x = 3 $ 4  # E: stray-char unexpected character '$'
run pi_gf|(left, right) timeout  # E: syntax
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1, 0.2])
