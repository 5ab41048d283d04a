# What the three transport programs of section 5.5.4 share (use "transport.cbl"): the reach that
# carries the ball, and where the ball sits on a hand that carries it alone.
use dexter

# The object reach of eq. 5.9 without its superior, so that each program names the grasp it
# transports in (the grasp force controller, or a rotation grasp against gravity); its own name
# lets the settings slow it (transport.settings.json: a ball on an open palm rolls off
# a hand that the default gain, 4/s, starts at 0.4 m/s).
def pi_carry|H(x) = phi_p|tau_p(H)^sigma_p(H)(x)

# The ball's centre above the fingertips of the hand it rests on (measured: 0.15 m on the left
# hand, 0.17 m on the right after the rotation grasp): a single hand carries its contacts to
# the goal less this.
const lift = [0.0, 0.0, 0.16]
