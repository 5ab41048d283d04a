"""The bimanual case study of thesis section 5.5: the beach ball held and re-grasped between
Dexter's hands and gravity. ``start`` places the hands for the held start, ``state`` reads
Table 5.6's eleven bits from a running program, ``session`` runs the checked programs of
``programs/bimanual_*.cbl`` and measures the ball, ``mdp`` is the manipulation MDP of
section 5.5.2 as a Gymnasium environment, ``search`` the breadth-first controller sequence of
section 5.4."""
