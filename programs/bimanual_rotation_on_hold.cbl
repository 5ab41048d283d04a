# The rotation gait of Table 5.7 in the form that goes furthest on the simulator: its first step,
# the slide, under the left hand's grasp against gravity (controller 1), and its second, the
# rotation grasp, in the null space of the grasp force controller (controller 5, eq. 5.11), which
# first holds the ball again (experiments/bimanual/README.md says why each, and how far it goes);
# from the held start (bimanual_start.cbl). The eleven objectives are Table 5.6's state bits,
# first bit first.
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
# Table 5.7, step 1, under controller 1: 10000001111 -> 00001001011
run pi_sp|(right)(f_r) <| pi_rgtheta|(left)^(left, grav) until perp_right timeout 60
# step 2, under the hold: both hands carry the ball round until the right is under it
# -> (10000001011) -> 00000010011
run pi_gf|(left, right) until held timeout 5
run pi_rgtheta|(right)^(right, grav) <| pi_gf|(left, right) until grasp_rg timeout 40
# step 3, the macro action in section 5.5.3's reading (the MDP's grasp_left_macro):
# -> 10000010111
run pi_sgx|(left)^(left, right) <| pi_rgtheta|(right)^(right, grav) until grasp_lr timeout 10
run pi_gf|(left, right) until held timeout 5
# step 4: -> 10000001111
run pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right) until grasp_lg timeout 40
