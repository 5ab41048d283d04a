# Controller 2 under controller 1 (Table 5.7 step 2).
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_rgtheta|(right)^(right, grav) <| pi_rgtheta|(left)^(left, grav) until grasp_rg timeout 40
