# Controller 1 under controller 2.
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_rgtheta|(left)^(left, grav) <| pi_rgtheta|(right)^(right, grav) until grasp_lg timeout 40
