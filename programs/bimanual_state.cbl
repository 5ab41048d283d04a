# Table 5.6's state of the bimanual case study (thesis section 5.4), used by every bimanual
# program (use "bimanual_state.cbl"): the eleven objectives are its bits, first bit first, and
# the constants are the references they and the controllers of Table 5.5 name
# (experiments/bimanual/README.md has every reading).
use dexter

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
