# The two-finger sliding grasp of the towel roll (section 4.5, Experiment 1), from one of the
# experiment's tilted starts (trial 7 of `cbl experiment grasp --seed 0`): the open hand beside
# the upright roll, palm toward its axis at mid-height, the line from r1 (F3) to r23 (F1 and F2,
# one above the other) tilted 0.39 rad from horizontal, so 1.18 rad from the roll's axis. The
# sliding grasp controller then turns the contacts over the roll's surface, by load-cell
# feedback alone, until the force and moment residuals vanish: the line ends perpendicular to
# the axis (pi/2). Run it with the experiment's settings (guarded-move gain 1.5/s, contact
# threshold 0.15 N, stall window 8 s, moment-residual gain 1.0; cbl/experiments/grasp.py says why):
#   cbl run programs/sliding_grasp.cbl --settings programs/sliding_grasp.settings.json
# The reach targets were solved by the experiment's set-up from where the roll stands (0.5,
# -0.15); no controller reads the roll's pose. The reaches list their contacts r3, r2, r1, the
# order the experiment's trial program lists them in; the settings slow the guarded move only
# (pi_gm.phi_p).
use dexter
scene "scenes/towel_roll.json"

const open_hand = [0.0, 0.7621, 0.7621, 0.7621]
# Watched, not run: F3's tip (r1) is at its reach target. The reach's own objective settles only
# as slowly as the hand opens under it (its projected gradient stays near 0.2/s for seconds), so
# the steps end on this watched one, judged by its rate.
objective away = phi_p^sigma_p(r1)([0.5883, -0.2439, 0.8195])
objective beside = phi_p^sigma_p(r1)([0.5778, -0.1444, 0.8195])
# Both virtual fingers touch and push against each other (a force residual has no value while a
# virtual finger touches nothing).
objective opposed = phi_fr^sigma_fr(r1, r23)
objective grasped = phi_fr^sigma_fr(r1, r23) & phi_mr^sigma_mr(r1, r23)

# beside the roll, 10 cm back along the approach; then in, the open fingers passing its sides
run phi_p|tau_p(r3, r2, r1)^sigma_p(r3, r2, r1)([0.4496, -0.2585, 0.9036],
    [0.4308, -0.2605, 0.8573], [0.5883, -0.2439, 0.8195])
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand)
    until away timeout 8
run phi_p|tau_p(r3, r2, r1)^sigma_p(r3, r2, r1)([0.4391, -0.159, 0.9036], [0.4203, -0.161, 0.8573],
    [0.5778, -0.1444, 0.8195])
    <| phi_k|tau_k(right_hand)^sigma_k(right_hand)(open_hand)
    until beside timeout 8
# each fingertip toward the axis until it touches (eq. 5.13; the targets lie inside the roll)
run pi_gm|(r1, r2, r3)([0.5549, -0.1461, 0.8195], [0.4455, -0.1575, 0.8573],
    [0.4456, -0.1581, 0.9036])
    until opposed timeout 4
# the sliding grasp (eq. 4.31)
run pi_sgx|(r1, r23) until grasped timeout 20
