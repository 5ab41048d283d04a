"""Effector transforms (eq. 3.4): Jacobians from a potential's domain to an output space."""
