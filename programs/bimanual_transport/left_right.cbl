# Object transport (section 5.5.4) in the grasp between both hands: the macro action pi_{l,r}
# has nothing to do from the held start (10000001111 already holds the ball between the hands,
# Fig. 5.7b), and the object reach (controller 10) carries the ball toward x_goal in the null
# space of the grasp force controller (eq. 5.9).
use dexter
use "../bimanual_state.cbl"
use "transport.cbl"
scene "../../scenes/beach_ball_held.json"

const x_goal = [0.5, 0.0, 1.25]  # where the ball's centre is to go: bound by each trial
objective at_goal = phi_p^sigma_p({left, right})(x_goal)

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
# the transport: judged by at_goal's error when the step ends, on its objective or its timeout
# (cbl/bimanual/transport.py, judge)
run pi_carry|({left, right})(x_goal) <| pi_gf|(left, right) until at_goal timeout 20
