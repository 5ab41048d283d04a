# A file of declarations that uses.cbl uses: a constant, a definition and two objectives.
use dexter
const x_l = [0.5, 0.15, 1.53]
def pi_reach|G(x) = phi_p|tau_p(G)^sigma_p(G)(x)
objective contact_left = phi_fmin^sigma_f(left)([0, 0, 0.5])
objective at_left = phi_p^sigma_p(left)(x_l)
