"""cbl: the control basis language.

Controllers in the notation of Huber, Grupen and Platt (potential|effector^sensor(reference)),
checked with feature-agreeing types and compiled for a simulated Dexter.
"""

__version__ = "0.1.0"
