# Classes of controllers of the localize-reach-grasp(-hold-transport) schema (section 7.2.1,
# eq. 7.14-7.18), as regular expressions over the canonical expanded token sequence. They are
# disjoint, as eq. 6.15 requires; `cbl check` warns if an edit makes two of them overlap.
use dexter

# eq. 7.14: position controllers that actuate the camera head.
class track = phi_p|tau_p(C*)^sigma_p(C*)(_)
# eq. 7.15: position controllers on manipulator resources, possibly subject to one another
# (pi_rmaj3 <| pi_pmaj). `_` is exactly one reference, so a transport is not a reach. cbl admits
# a posture of the hand or arm as the highest priority (the preshape the reach carries: the open
# hand of programs/localize_reach_grasp.cbl).
class reach = (phi_p|tau_p(A*)^sigma_p(A*)(_) <| )* phi_p|tau_p(A*)^sigma_p(A*)(_) ( <| phi_k|tau_k(H*)^sigma_k(H*)(_))?
# The guarded move that closes the fingers on the object (eq. 5.13), the arm possibly held by a
# posture. Not one of section 7.2's classes (Dexter's grasp step began from the reach); cbl's
# programs close before they slide. Under a posture the guarded move's expansion is grouped,
# "( ... ) <| phi_k...": the two Xi are its brackets (a pattern's spaced "(" is a group).
class close = pi_gm|A*(_) | Xi pi_gm|A*(_) Xi <| phi_k|tau_k(H*)^sigma_k(H*)(_)
# eq. 7.16: controllers referenced to a grasp. The thesis's pi_g is written here as the three
# grasp controllers of chapter 4, whose effector transforms differ (tau_mr, tau_mrx, tau_mrr).
class grasp = Xi* ( pi_g|A*^Xi* | pi_sgx|A*^Xi* | pi_rgtheta|A*^Xi* ) Xi*
# eq. 7.17: the grasp force controller.
class hold = pi_gf|A*
# eq. 7.18: a position controller subject to the grasp force controller.
class transport = phi_p|tau_p(A*)^sigma_p(A*)(_) <| pi_gf|A*
