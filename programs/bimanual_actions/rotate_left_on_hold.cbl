# Controller 1 under controller 5 (Table 5.7 step 4).
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right) until grasp_lg timeout 40
