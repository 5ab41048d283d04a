# Controller 2 under controller 5.
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_rgtheta|(right)^(right, grav) <| pi_gf|(left, right) until grasp_rg timeout 40
