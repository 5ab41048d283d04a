# Lints: look-alike Unicode, a resource listed twice, a sensor and an effector over different resources.
use dexter
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, −0.1, 0.2])  # E: look-alike the minus sign (U+2212) looks like '-'
run phi_p|tau_p（r1)^sigma_p(r1)([0.5, 0.1, 0.2])  # E: look-alike a fullwidth '('
scene “x.json”  # E: look-alike a left smart quote
run pi_gf|(r1, r1)  # W: repeated-resource lists r1 twice
run phi_p|tau_p(r1)^sigma_p(r2)([0.5, 0.1, 0.2])  # W: resource-mismatch are over different resources
run pi_sgx|(r1)^(r1, r23) timeout 1  # sensing a contact held still while r1 slides against it: no warning
run pi_s|(r1, r23)(pi_gx|(r1, r23)^(r1, r23, grav))
