# Controller 5 of Table 5.5 (the grasp force controller, eq. 5.8) holding the ball for 2 s from the
# held start.
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
run pi_gf|(left, right) for 2
