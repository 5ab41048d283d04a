# Definitions: names in a body resolve at the definition; errors inside a vocabulary definition
# are reported at the user's call.
use dexter
def pi_a|T(x) = phi_p|tau_p(T)^sigma_p(Q)(x)  # E: unknown-name unknown resource 'Q' in pi_a
def pi_b|T = phi_p|tau_p(T)^sigma_p(T)(x_far)  # E: unknown-name unknown name 'x_far' in pi_b
def pi_c|T = pi_nothing|T  # E: unknown-name unknown defined controller 'pi_nothing'
def pi_d|T^T = pi_g|T^T  # E: duplicate names its bar and hat lists the same
run pi_sgx|(grav)  # E: resource-kind (in the expansion of pi_sgx
run pi_gf|(r1, r23)^(l1, l23)  # E: arity takes one resource list, not two
