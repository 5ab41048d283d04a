# Controller 2 of Table 5.5, the right hand's rotation grasp against gravity (eq. 4.41), in the
# null space of the grasp force controller (controller 5: regrasping while holding, eq. 5.11),
# from the right hand beside the ball (scenes/beach_ball_side.json) after its guarded move
# (controller 12). The rotation grasp turns both hands about the ball's centre, the ball between
# them (tau_rc), until the right hand is under it.
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_side.json"

run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
run pi_rgtheta|(right)^(right, grav) <| pi_gf|(left, right) until grasp_rg timeout 20
