# Holds what belongs to one program: a used file is declarations only.
use dexter
scene "../../../../scenes/empty.json"
const x_r = [0.5, -0.15, 1.53]
run pi_gm|(right)(x_r) timeout 1
