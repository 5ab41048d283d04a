# An error of its own: a 2-vector where a position is 3 numbers.
use dexter
const x_bad = [0.5, 0.15]
objective at_bad = phi_p^sigma_p(left)(x_bad)
