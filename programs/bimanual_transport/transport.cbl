# What the three transport programs of section 5.5.4 share (use "transport.cbl"): the reach that
# carries the ball, and where the ball sits on a hand that carries it alone.
use dexter

# The object reach of eq. 5.9 without its superior, so that each program names the grasp it
# transports in (the grasp force controller, or a rotation grasp against gravity); its own name
# lets the settings slow it (transport.settings.json: a ball on an open palm rolls off
# a hand that the default gain, 4/s, starts at 0.4 m/s).
def pi_carry|H(x) = phi_p|tau_p(H)^sigma_p(H)(x)

# One hand's carry: each of its three contacts moves by the error of their centroid (the
# virtual contact's position, eq. 4.32), so the hand translates without turning. The reach of
# the centroid alone leaves the hand's orientation to the arm's spare joints: as the arm
# stretched the palm tilted 11-18 degrees and the ball rolled 5 cm to the palm's edge (the left
# hand at y +0.4) or off it (+0.6). Each contact's reference is its own position plus that
# error, so the three errors are one.
def pi_carry_left(x) =
    phi_p|tau_p(l1, l2, l3)^sigma_p(l1, l2, l3)(sigma_p(l1) + (x - sigma_p(left)),
    sigma_p(l2) + (x - sigma_p(left)), sigma_p(l3) + (x - sigma_p(left)))
def pi_carry_right(x) =
    phi_p|tau_p(r1, r2, r3)^sigma_p(r1, r2, r3)(sigma_p(r1) + (x - sigma_p(right)),
    sigma_p(r2) + (x - sigma_p(right)), sigma_p(r3) + (x - sigma_p(right)))

# The ball's centre above the fingertips of the hand it rests on (measured: 0.15 m on the left
# hand, 0.17 m on the right after the rotation grasp): a single hand carries its contacts to
# the goal less this.
const lift = [0.0, 0.0, 0.16]
