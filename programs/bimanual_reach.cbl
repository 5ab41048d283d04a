# Controller 10 of Table 5.5, from the held start: the object reach (the ball between the hands,
# gamma_obj = {left, right}) under the grasp force controller.
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
run phi_p|tau_p({left, right})^sigma_p({left, right})(x_obj) <| pi_gf|(left, right) until at_obj
    timeout 10
