# Controller 12 of Table 5.5, the right hand's guarded move (eq. 5.13), run for 1.5 s toward the
# centre of the beach ball resting on the open left hand: it stops pressing with kappa_gm = 0.5 N.
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

run pi_gm|(right)(x_down) for 1.5
