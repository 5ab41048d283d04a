"""The runtime: checked controllers lowered to plans bound to implementations, run on Dexter.

Pipeline: :mod:`cbl.runtime.plan` lowers a :class:`cbl.compiler.check.TypedStep` into a plan of
numeric nodes whose potentials, sensors and effectors are found by name in
:mod:`cbl.runtime.registry`; :mod:`cbl.runtime.compose` evaluates a plan in one control cycle
(eq. 3.5, 3.29, 3.30-3.31); :mod:`cbl.runtime.convergence` tracks objectives and state bits
(section 3.4.2); :mod:`cbl.runtime.program` runs a program's steps and writes the results.
"""
