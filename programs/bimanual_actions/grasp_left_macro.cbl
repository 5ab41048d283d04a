# The first macro action of section 5.5.3 (Table 5.7 step 3): controller 3, the left hand's
# sliding grasp against the right, under controller 2, then the squeeze (controller 5).
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_sgx|(left)^(left, right) <| pi_rgtheta|(right)^(right, grav) until grasp_lr timeout 10
run pi_gf|(left, right) until held timeout 5
