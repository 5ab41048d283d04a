# The guarded move of issue 13's case: the right hand's three fingertips, palm down 5 cm above
# the table, each aimed 25 cm below the table top (the test binds the targets it solves).
use dexter

const gm_r1 = [0.55, -0.15, 0.5]
const gm_r2 = [0.45, -0.17, 0.5]
const gm_r3 = [0.45, -0.13, 0.5]

run pi_gm|(r1, r2, r3)(gm_r1, gm_r2, gm_r3) timeout 5
