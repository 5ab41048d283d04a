# Reach (section 3.1.1): move the right hand's opposing fingertip r1 to a point above the table.
use dexter
scene "../scenes/empty.json"
run phi_p|tau_p(r1)^sigma_p(r1)([0.5, -0.3, 0.9]) until converged timeout 5
