"""cbl: the control basis language.

Controllers in the notation of Huber, Grupen and Platt (potential|effector^sensor(reference)),
checked with feature-agreeing types and compiled for a simulated Dexter.
"""

from pathlib import Path

__version__ = "0.1.0"

# The source tree this package runs from (an editable install): programs/, scenes/ and editors/
# are there, found from here whatever the current folder.
CHECKOUT = Path(__file__).resolve().parents[1]
