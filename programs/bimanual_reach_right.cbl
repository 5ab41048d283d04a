# Controller 8 of Table 5.5, from the held start: the right hand's reach away to x_r while the
# left hand holds the ball against gravity (controller 1).
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
run phi_p|tau_p(right)^sigma_p(right)(x_r) <| pi_rgtheta|(left)^(left, grav) until at_right
    timeout 10
