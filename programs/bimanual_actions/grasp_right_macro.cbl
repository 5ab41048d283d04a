# The second macro action: controller 4, the right hand's sliding grasp against the left,
# under controller 1, then the squeeze (controller 5).
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_sgx|(right)^(right, left) <| pi_rgtheta|(left)^(left, grav) until grasp_lr timeout 10
run pi_gf|(left, right) until held timeout 5
