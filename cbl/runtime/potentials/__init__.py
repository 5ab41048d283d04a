"""Artificial potentials (eq. 3.1): one scalar error function per domain, with its gradient."""
