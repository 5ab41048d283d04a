# Controller 7 under controller 5: slide the right hand to the side of the ball (eq. 5.14).
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_sp|(right)(f_r) <| pi_gf|(left, right) until perp_right timeout 60
