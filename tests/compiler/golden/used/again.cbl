# Declares x_l as state.cbl does: two used files cannot both declare it.
use dexter
const x_l = [0.5, 0.15, 1.53]
