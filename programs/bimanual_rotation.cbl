# The rotation gait Dexter learned (Table 5.7) from the held start (bimanual_start.cbl).
# The eleven objectives are Table 5.6's state bits, first bit first (experiments/bimanual/README.md
# has every reading).
use dexter
scene "../scenes/beach_ball_held.json"

const f_l = [0.0, -1.0, 0.0]  # left contact on the side of the ball (eq. 5.14)
const f_r = [0.0, 1.0, 0.0]
# kappa_gm of the contact bits: phi_fmin compares magnitudes, so only its length counts (the
# thesis's kappa_gm * unit(sigma_f) vanishes with the force and would set the bit with no contact)
const kappa_contact = [0.0, 0.0, 0.5]
const x_l = [0.5, 0.15, 1.53]  # Table 5.6's "arbitrary" reference positions, above the ball
const x_r = [0.5, -0.15, 1.53]
const x_obj = [0.5, 0.1, 1.25]
const x_down = [0.5, 0.0, 1.25]  # the right hand's guarded move: down toward the ball's centre

objective contact_left = phi_fmin^sigma_f(left)(kappa_contact)
objective contact_right = phi_fmin^sigma_f(right)(kappa_contact)
objective grasp_lr = phi_fr^sigma_fr(left, right) & phi_mr^sigma_mr(left, right)
objective grasp_lg = phi_fr^sigma_fr(left, grav) & phi_mr^sigma_mr(left, grav)
objective grasp_rg = phi_fr^sigma_fr(right, grav) & phi_mr^sigma_mr(right, grav)
objective perp_left = phi_fr^sigma_fr(left)(f_l)
objective perp_right = phi_fr^sigma_fr(right)(f_r)
objective at_left = phi_p^sigma_p(left)(x_l)
objective at_right = phi_p^sigma_p(right)(x_r)
objective at_obj = phi_p^sigma_p({left, right})(x_obj)
objective held = phi_f^sigma_fi(left, right)(sigma_c(left, right))

run pi_gm|(right)(x_down) until contact_right timeout 5
run pi_gf|(left, right) until held timeout 5
# Table 5.7, step 1: 10000001111 -> 00001001011
run pi_sp|(right)(f_r) <| pi_gf|(left, right) until perp_right timeout 60
# step 2 (the table prints phi_rgtheta for the superior; it is controller 1, pi_rgtheta):
# -> 00000010011
run pi_rgtheta|(right)^(right, grav) <| pi_rgtheta|(left)^(left, grav) until grasp_rg timeout 40
# step 3, the macro action, as Table 5.7 prints it (pi_sgx|{l, r}), then the squeeze:
# -> 10000010111. Section 5.5.3's text moves only the left hand, pi_sgx|(left)^(left, right):
# that reading is the MDP's action (bimanual_actions/grasp_left_macro.cbl).
run pi_sgx|(left, right) <| pi_rgtheta|(right)^(right, grav) until grasp_lr timeout 10
run pi_gf|(left, right) until held timeout 5
# step 4: -> 10000001111
run pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right) until grasp_lg timeout 40
