# Controller 7 of Table 5.5: slide the right hand to the side of the ball (eq. 5.14) while the
# left hand holds the ball against gravity (controller 1), from the held start.
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
run pi_sp|(right)(f_r) <| pi_rgtheta|(left)^(left, grav) until perp_right timeout 60
