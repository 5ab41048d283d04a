# Definitions are checked where they are declared: a body that types for no resource list is an
# error at the def, even unused; one that fails only for some arguments is reported at each call.
use dexter
def pi_mix|T = pi_gx|T <| pi_gf|T  # E: output-mismatch pi_mix|T cannot type-check for any resource list
def pi_near|T = phi_p|tau_p(T)^sigma_p(T)([0.5, 0.1, 0.2])
def pi_toward|T(x) = phi_p|tau_p(T)^sigma_p(T)(x)
def pi_cam|C = phi_p|tau_p(C)^sigma_p(C)([0, 0, 0])  # (cameras fail, contacts work: no error here)
run pi_near|(r1, r2)  # E: reference-mismatch expects Position[2] (in the expansion of pi_near)
run pi_near|r1
run pi_near|(r2, r3)  # E: reference-mismatch sensor sigma_p(r2, r3) expects Position[2] (in the expansion of pi_near)
run pi_toward|r1([0.5, 0.1, 0.2])
