# Controller 5 of Table 5.5 on its own: the grasp force controller squeezes the ball between the
# hands until LEFT/RIGHT HOLD (eq. 5.8). The rotation grasps under pi_gf need the hold first:
# after the slide under controller 1 no HOLD bit is set (bimanual_rotation_on_hold.cbl, step 2).
# An action of the bimanual MDP (cbl/bimanual/mdp.py): it runs from wherever the last left the robot.
use dexter
use "../bimanual_state.cbl"
scene "../../scenes/beach_ball_held.json"

run pi_gf|(left, right) until held timeout 5
