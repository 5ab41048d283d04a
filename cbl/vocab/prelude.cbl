# The control basis prelude: resource kinds, spaces, potentials, sensor and effector transforms,
# and the defined controllers of the thesis (Appendix A). Types only: the runtime registers an
# implementation for every transform declared here and refuses to start if one is missing. The
# equation each implements is stored with its implementation (`cbl vocab` lists both).
#
# A sensor's range and an effector's row space name a space; "each" means one item per resource
# (sigma_p(r1, r23) yields Position[2], eq. 3.10); without it the transform yields one item for
# all its resources (sigma_fr(r1, r23) yields the one net force residual, eq. 4.11).

# ---- resource kinds (section 3.1, 4.4) ----
kind contact
kind gravity sensor_only      # the gravitational virtual contact: sensed, never actuated (4.4.2)
kind camera
kind head
kind joints

# ---- spaces ----
space Position(3)                        # Cartesian position [m]
space ImagePosition(2)                   # image-plane position [px]
space ImageDisplacement(2) tangent ImagePosition   # image-plane offset [px]
space Orientation(3)                     # orientation, axis-angle [rad]
space Force(3)                           # force [N]
space Moment(3)                          # moment [N m]
space Posture(joints)                    # joint angles [rad], one per joint of the groups
space Joint(joints) actuator             # joint displacements: the configuration space
space Surface(2)                         # displacement in a contact's surface coordinates (eq. 4.3)
space Displacement(3) tangent Position   # Cartesian contact displacement [m] (eq. 4.27)
space Rotation(3) tangent Orientation    # rotation of the contacts about their centroid (eq. 4.38)
space Direction(3)                       # a unit vector
space Scalar(1)

# ---- artificial potentials (chapter 3, 4) ----
potential phi_p : Position | ImagePosition   # position
potential phi_r : Orientation                # orientation
potential phi_f : Force                      # force
potential phi_m : Moment                     # moment
potential phi_k : Posture                    # joint posture
potential phi_fr : Force                     # force residual
potential phi_mr : Moment                    # moment residual
# force at least the reference's magnitude: the contact bits of Table 5.6 (a force "greater than
# kappa_gm"); cbl/runtime/potentials/threshold.py says why phi_f cannot be that bit
potential phi_fmin : Force

# ---- sensor transforms ----
sensor sigma_p(contact+) -> Position each    # forward kinematics
sensor sigma_p(head) -> ImagePosition        # where the head looks, in the image plane
sensor sigma_r(contact+) -> Orientation each
sensor sigma_f(contact+) -> Force each       # contact forces
sensor sigma_m(contact+) -> Moment each
sensor sigma_k(joints+) -> Posture           # joint angles
sensor sigma_n(contact+) -> Direction each   # unit surface normals
sensor sigma_fr(contact|gravity+) -> Force   # force residual
sensor sigma_mr(contact|gravity+) -> Moment  # moment residual
sensor sigma_c(contact+) -> Force each       # grasp force reference
# Internal contact forces: each contact's force less an equal share of their net force, what a
# hold is judged on once the contacts carry the object's weight (cbl's; section 7.4.2).
sensor sigma_fi(contact+) -> Force each
# vision (section 7.1.1)
sensor sigma_cent2(camera) -> ImagePosition           # blob centroid in one image
sensor sigma_maj2(camera) -> ImageDisplacement        # blob major half-axis in one image
sensor sigma_min2(camera) -> ImageDisplacement        # blob minor half-axis in one image
# Triangulation takes the values of two image-position sensors, one per camera of the stereo
# pair: sigma_tri(sigma_cent2(cam_l), sigma_cent2(cam_r)) is eq. 7.2 as written.
sensor sigma_tri(ImagePosition, ImagePosition) -> Position
sensor sigma_cent3(camera, camera) -> Position        # triangulated centroid
sensor sigma_maj3(camera, camera) -> Displacement     # major half-axis
sensor sigma_min3(camera, camera) -> Displacement     # minor half-axis
sensor sigma_ecc(camera, camera) -> Scalar            # eccentricity |maj3| / |min3|
sensor sigma_phi(camera, camera) -> Scalar            # elevation of the major axis [rad]
sensor sigma_len(camera, camera) -> Scalar            # length 2 |maj3| [m]

# ---- effector transforms ----
effector tau_p(contact+) : Position each -> Joint     # position Jacobians
effector tau_p(head) : ImagePosition -> Joint         # image Jacobian of the pan-tilt unit
effector tau_r(contact+) : Orientation each -> Joint
# the hands turned about the held object's centre of mass, the object and the other hand on it
# carried along: the rotation grasp's effector (section 4.4.2)
effector tau_rc(contact+) : Orientation each -> Joint
effector tau_f(contact+) : Force each -> Joint        # K_j^-1 J
effector tau_m(contact+) : Moment each -> Joint
effector tau_k(joints+) : Posture -> Joint            # joint selection
effector tau_fr(contact+) : Force -> Surface each     # surface coordinates
effector tau_mr(contact+) : Moment -> Surface each    # surface coordinates
effector tau_frx(contact+) : Force -> Displacement each    # tangent plane
effector tau_mrx(contact+) : Moment -> Displacement each
effector tau_frr(contact+) : Force -> Rotation        # rotations
effector tau_mrr(contact+) : Moment -> Rotation       # rotations
effector tau_gf(contact+) : Force each -> Joint       # object-frame grasp force

# ---- gains used by the definitions ----
const kappa_f = 1.0      # sliding contact force [N] (eq. 4.24)
const kappa_gm = 0.5     # guarded-move contact force [N] (eq. 5.13)

# ---- defined controllers (Appendix A) ----
# Grasp controller in surface coordinates (eq. 4.18).
def pi_g|T^S = phi_mr|tau_mr(T)^sigma_mr(S) <| phi_fr|tau_fr(T)^sigma_fr(S)
# Sliding controller (eq. 4.24).
def pi_s|T(x) = phi_p|tau_p(T)^sigma_p(T)(x) <| phi_f|tau_f(T)^sigma_f(T)(kappa_f * sigma_n(T))
# Sliding with posture optimisation (eq. 4.26); Q names the joint groups to condition. The
# posture potential's zero reference is the configuration farthest from the joint limits (eq. 3.24).
def pi_sq|T^Q(x) =
    phi_p|tau_p(T)^sigma_p(T)(x)
    <| phi_k|tau_k(Q)^sigma_k(Q)
    <| phi_f|tau_f(T)^sigma_f(T)(kappa_f * sigma_n(T))
# Grasp controller in Cartesian space (eq. 4.30).
def pi_gx|T^S = phi_mr|tau_mrx(T)^sigma_mr(S) <| phi_fr|tau_frx(T)^sigma_fr(S)
# Sliding grasp controller (eq. 4.31).
def pi_sgx|T^S = pi_s|T(pi_gx|T^S)
# Grasp controller in orientation space (eq. 4.40).
def pi_gtheta|T^S = phi_mr|tau_mrr(T)^sigma_mr(S) <| phi_fr|tau_frr(T)^sigma_fr(S)
# Rotation grasp controller (eq. 4.41). The thesis writes tau_r; its text (section 4.4.2) has the
# controlled contact "rotate ... (and the entire object along with it)", which is tau_rc.
def pi_rgtheta|T^S = phi_r|tau_rc(T)^sigma_r(T)(pi_gtheta|T^S)
# Grasp force controller (eq. 5.8).
def pi_gf|M = phi_f|tau_gf(M)^sigma_f(M)(sigma_c(M))
# Transport (eq. 5.9): move the contacts while the grasp force controller holds.
def pi_trans|M(x) = phi_p|tau_p(M)^sigma_p(M)(x) <| pi_gf|M
# Guarded move (eq. 5.13): stop on contact, kappa_gm times the unit force direction.
def pi_gm|M(x) =
    phi_p|tau_p(M)^sigma_p(M)(x) <| phi_f|tau_f(M)^sigma_f(M)(kappa_gm * unit(sigma_f(M)))
# Slide to position (eq. 5.14). The thesis writes tau_fr, whose output is in surface coordinates;
# the sliding controller's position potential needs a Cartesian displacement, so this uses
# tau_frx (eq. 4.27), which is what makes the nested reference type-check (eq. 3.29).
def pi_sp|T^S(f) = pi_s|T(phi_fr|tau_frx(T)^sigma_fr(S)(f))
