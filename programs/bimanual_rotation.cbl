# The rotation gait Dexter learned (Table 5.7) from the held start (bimanual_start.cbl).
# The eleven objectives are Table 5.6's state bits, first bit first (experiments/bimanual/README.md
# has every reading).
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
# Table 5.7, step 1: 10000001111 -> 00001001011
run pi_sp|(right)(f_r) <| pi_gf|(left, right) until perp_right timeout 60
# step 2 (the table prints phi_rgtheta for the superior; it is controller 1, pi_rgtheta):
# -> 00000010011
run pi_rgtheta|(right)^(right, grav) <| pi_rgtheta|(left)^(left, grav) until grasp_rg timeout 40
# step 3, the macro action, as Table 5.7 prints it (pi_sgx|{l, r}), then the squeeze:
# -> 10000010111. Section 5.5.3's text moves only the left hand, pi_sgx|(left)^(left, right):
# that reading is the MDP's action (bimanual_actions/grasp_left_macro.cbl).
run pi_sgx|(left, right) <| pi_rgtheta|(right)^(right, grav) until grasp_lr timeout 10
run pi_gf|(left, right) until held timeout 5
# step 4: -> 10000001111
run pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right) until grasp_lg timeout 40
