# Object transport (section 5.5.4) in the left hand's grasp against gravity: from the held start
# the macro action pi_{l,g} re-grasps (the right hand leaves the ball to the left hand,
# controller 8 under controller 1: 00100001001, Fig. 5.7a), then the left hand carries the ball
# toward x_goal in the null space of that grasp.
use dexter
use "../bimanual_state.cbl"
use "transport.cbl"
scene "../../scenes/beach_ball_held.json"

const x_goal = [0.5, 0.0, 1.25]  # where the ball's centre is to go: bound by each trial
objective at_goal = phi_p^sigma_p(left)(x_goal - lift)

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
# the macro action
run phi_p|tau_p(right)^sigma_p(right)(x_r) <| pi_rgtheta|(left)^(left, grav) until at_right
    timeout 10
# the transport: judged by at_goal's error when the step ends, on its objective or its timeout
# (cbl/bimanual/transport.py, judge)
run pi_carry_left(x_goal - lift) <| pi_rgtheta|(left)^(left, grav) until at_goal timeout 20
