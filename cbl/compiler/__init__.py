"""The cbl front end: parse -> expand -> check, plus canonical form, tokens and patterns.

>>> from cbl.compiler import check_expr, canonical
>>> r = check_expr("pi_sgx|(r1, r23)")
>>> r.ok, r.typed.output.kind
(True, 'Joint')
>>> canonical("φ_p|τ_p(r1)^σ_p(r1)([0.55, -0.25, 0.12]) ◁ π_gf|(left, right)")
'phi_p|tau_p(r1)^sigma_p(r1)([0.55, -0.25, 0.12]) <| pi_gf|(left, right)'
"""

from cbl.compiler.api import (ExprResult, canonical, check_expr, check_file, check_source, classes_of,
                              expanded_tokens)
from cbl.compiler.parse import ParseFailed, parse, parse_expr

__all__ = ["parse", "parse_expr", "ParseFailed", "check_source", "check_file", "check_expr",
           "ExprResult", "canonical", "expanded_tokens", "classes_of"]
