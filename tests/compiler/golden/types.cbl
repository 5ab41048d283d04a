# One error per type rule of section 3.1-3.4, each naming both sides.
use dexter
# rule 1: sensor range vs potential domain (eq. 3.2)
run phi_p|tau_p(r1)^sigma_f(r1)  # E: sensor-mismatch sensor sigma_f(r1) yields Force[1] but potential phi_p expects Position
# rule 2: effector row space vs potential domain (eq. 3.4)
run phi_p|tau_f(r1)^sigma_p(r1)  # E: effector-mismatch effector tau_f(r1) has rows Force[1]
run phi_p|tau_p(r1)^sigma_p(r1, r2)  # E: effector-mismatch Position[1]
# rule 3: references (eq. 3.5, 3.27, 3.29)
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.1])  # E: reference-mismatch is 2 numbers
run phi_p|tau_p(r1, r2)^sigma_p(r1, r2)([0.5, 0.1, 0.1, 0.5, 0.2, 0.1])  # E: reference-mismatch is 6 numbers
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_f(r1))  # E: reference-mismatch Force[1]
run pi_s|(r1, r23)(pi_g|(r1, r23))  # E: reference-mismatch outputs Surface[2]
# rule 4: one output space in a subject-to list (section 3.3)
run pi_g|(r1, r23) <| phi_p|tau_p(r1)^sigma_p(r1)([0.5, 0.0, 0.1])  # E: output-mismatch outputs Surface[2]
run pi_gx|(r1, r23) <| pi_gx|(l1, l23)  # E: output-mismatch
# rule 5: resources fit the transform
run phi_fr|tau_fr(r1, grav)^sigma_fr(r1, grav)  # E: resource-kind cannot actuate gravity resource grav
run phi_p|tau_p(cam_l)^sigma_p(cam_l)  # E: resource-kind
run phi_k|tau_k(r1)^sigma_k(r1)  # E: resource-kind
run phi_fr|tau_fr(r1, {r2, cam_l})^sigma_fr(r1, r23)  # E: virtual-contact mixes resource kinds
# rule 6: arity, recursion, finiteness
run pi_sgx  # E: arity needs a resource list
run pi_s|(r1)  # E: arity needs 1 reference
run pi_gf|(left, right)([0.1, 0.2, 0.3])  # E: arity takes no reference
const big = 1e999  # E: non-finite not a finite number
const q = 1.0 / 0.0  # E: non-finite division by zero
def pi_loop|T = pi_loop|T <| phi_p|tau_p(T)^sigma_p(T)  # E: recursive
# run steps must output joint commands
run pi_gx|(r1, r23)  # E: not-executable not joint commands
run phi_f^sigma_f(r1)  # E: not-executable objective
# a missing sensor
run phi_p|tau_p(r1)  # E: missing-sensor
# arithmetic that does not agree
run phi_p|tau_p(r1)^sigma_p(r1)(sigma_p(r1) + sigma_f(r1))  # E: type cannot add

# step clauses: while takes an objective, for runs a fixed positive time and takes no until
objective held = phi_f^sigma_f(left, right)(sigma_c(left, right))
run pi_gf|(left, right) while held for 2
run pi_gf|(left, right) until held while held timeout 3
run pi_gf|(left, right) until held for 2  # E: step cannot also end `until`
run pi_gf|(left, right) while held for 0  # E: type for 0 s is not a positive duration
