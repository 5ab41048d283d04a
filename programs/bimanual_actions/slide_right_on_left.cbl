# Controller 7 under controller 1: slide the right hand to the side of the ball (eq. 5.14) while the
# left hand holds it against gravity.
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_sp|(right)(f_r) <| pi_rgtheta|(left)^(left, grav) until perp_right timeout 60
