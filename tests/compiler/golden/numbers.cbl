# Non-finite numbers are errors wherever they are written, and a constant's error is reported once.
use dexter
def pi_far|T = phi_p|tau_p(T)^sigma_p(T)([1e400, 0, 0])  # E: non-finite this number is not a finite number
const k = 1e400  # E: non-finite this number is not a finite number
run phi_p|tau_p(r1)^sigma_p(r1)([k, 0, 0])
const j = [1, sigma_p(r1)]  # E: type items of one reference differ in size
run phi_p|tau_p(r1)^sigma_p(r1)(j)
