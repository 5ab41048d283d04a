# The held start of the bimanual case study (thesis section 5.5.3): the beach ball rests on the
# open left hand, palm up; the right hand's guarded move (Table 5.5, controller 12) comes down
# onto it and the grasp force controller (controller 5) squeezes the ball between the hands.
# Ends in the start state 10000001111: held left/right, the left hand opposing gravity, both
# hands in contact. The eleven objectives are Table 5.6's state bits, first bit first
# (experiments/bimanual/README.md has every reading).
use dexter
use "bimanual_state.cbl"
scene "../scenes/beach_ball_held.json"

run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
