# Object transport (section 5.5.4) in the right hand's grasp against gravity: from the held start
# the macro action pi_{r,g} re-grasps as the rotation gait's first steps do (the slide to the
# side under controller 1, the hold, the rotation grasp under the hold: 00000010011), and the
# left hand leaves the ball to the right (00010010010, Fig. 5.7c); then the right hand carries
# the ball toward x_goal in the null space of that grasp.
use dexter
use "../bimanual_state.cbl"
use "transport.cbl"
scene "../../scenes/beach_ball_held.json"

const x_goal = [0.5, 0.0, 1.25]  # where the ball's centre is to go: bound by each trial
objective at_goal = phi_p^sigma_p(right)(x_goal - lift)

# the held start (bimanual_start.cbl): controllers 12 and 5
run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
# the macro action: Table 5.7's steps 1 and 2 as bimanual_rotation_on_hold.cbl runs them
run pi_sp|(right)(f_r) <| pi_rgtheta|(left)^(left, grav) until perp_right timeout 60
run pi_gf|(left, right) until held timeout 5
run pi_rgtheta|(right)^(right, grav) <| pi_gf|(left, right) until grasp_rg timeout 40
# ... and the left hand leaves, slowly (the default gain rolls the ball off the right hand)
run pi_carry|(left)(x_l) <| pi_rgtheta|(right)^(right, grav) until at_left timeout 20
# the transport: judged by at_goal's error when the step ends, on its objective or its timeout
# (cbl/bimanual/transport.py, judge)
run pi_carry_right(x_goal - lift) <| pi_rgtheta|(right)^(right, grav) until at_goal timeout 20
