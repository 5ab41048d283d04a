# Warnings do not fail a check: an unused parameter, overlapping classes (eq. 6.15).
use dexter
def pi_unused|T(x) = phi_p|tau_p(T)^sigma_p(T)([0.5, 0.0, 0.1])  # W: unused-param parameter x of pi_unused is never used
class reach = Xi* phi_p|tau_p(A*)^sigma_p(A*)(Xi*)
class transport = phi_p|tau_p(A*)^sigma_p(A*)(_) <| pi_gf|A*  # W: class-overlap class transport lies inside class reach
