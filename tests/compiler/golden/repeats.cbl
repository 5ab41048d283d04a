# Each mistake is reported once, at the name the user wrote; every unknown resource is reported.
use dexter
run pi_sgx|(r1, r32)  # E: unknown-name unknown resource 'r32'
run pi_rgtheta|(left)^(left, gravity)  # E: unknown-name unknown resource 'gravity'
objective q = [1, 2, 3]  # E: not-objective expected an objective, found a vector
run pi_gf|(left, right) until q
run phi_p|tau_p(r9)^sigma_p(r9)  # E: unknown-name unknown resource 'r9'
run pi_gf|(LEFT, right)  # E: unknown-name unknown resource 'LEFT'
