# The beach-ball rotation gait Dexter learned (Table 5.7): regrasps that keep the ball held,
# each controller running in the null space of one that preserves force closure (section 5.5).
use dexter
scene "../scenes/beach_ball.json"

objective held = phi_f^sigma_f(left, right)(sigma_c(left, right))
const f_r = [0.0, 1.0, 0.0]

run pi_sp|(right)(f_r) <| pi_gf|(left, right) timeout 10
run pi_rgtheta|(right)^(right, grav) <| pi_rgtheta|(left)^(left, grav) timeout 10
run pi_sgx|(left, right) <| pi_rgtheta|(right)^(right, grav) timeout 10
run pi_gf|(left, right) until held timeout 5
run pi_rgtheta|(left)^(left, grav) <| pi_gf|(left, right) timeout 10
