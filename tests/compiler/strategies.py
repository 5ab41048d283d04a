"""Hypothesis strategies for controller syntax trees built from Dexter's vocabulary names."""

from __future__ import annotations

from hypothesis import strategies as st

from cbl.compiler import ast

POTENTIALS = ["phi_p", "phi_r", "phi_f", "phi_k", "phi_fr", "phi_mr"]
SENSORS = ["sigma_p", "sigma_f", "sigma_n", "sigma_fr", "sigma_c", "sigma_cent3", "sigma_maj3"]
EFFECTORS = ["tau_p", "tau_f", "tau_fr", "tau_mrx", "tau_gf", "tau_k"]
RESOURCES = ["r1", "r2", "r3", "r23", "l1", "left", "right", "grav", "cam_l", "pan_tilt", "right_arm", "T"]
DEFINED = ["pi_g", "pi_sgx", "pi_gf", "pi_trans", "pi_rmaj3", "pi_unknown"]
NAMES = ["k_f", "x_top", "theta", "kappa", "pi", "a1"]
FUNCS = ["unit", "norm", "line", "plane", "cone"]

res_name = st.sampled_from(RESOURCES).map(ast.ResourceName)
res_arg = st.recursive(res_name, lambda inner: st.lists(inner, min_size=1, max_size=3)
                       .map(lambda xs: ast.VirtualContact(tuple(xs))), max_leaves=4)
res_list = st.lists(res_arg, min_size=1, max_size=3).map(tuple)
# A sensor over resources, or over other sensors (sigma_tri(sigma_cent2(cam_l), ...), eq. 7.2).
sensor = st.recursive(
    st.builds(ast.Transform, st.sampled_from(SENSORS), res_list),
    lambda inner: st.builds(lambda name, inputs: ast.Transform(name, (), inputs=tuple(inputs)),
                            st.sampled_from(["sigma_tri"] + SENSORS), st.lists(inner, min_size=1, max_size=3)),
    max_leaves=4)
effector = st.builds(ast.Transform, st.sampled_from(EFFECTORS), res_list)
number = st.one_of(st.integers(0, 1000).map(lambda i: ast.Number(float(i), integer=True)),
                   st.floats(0, 1e6, allow_nan=False, allow_infinity=False).map(ast.Number))


def _group(items):
    if len(items) == 1 and isinstance(items[0], ast.ResourceName):
        return st.sampled_from([True, False]).map(lambda p: ast.ResourceGroup(items, p))
    return st.just(ast.ResourceGroup(items, True))


group = res_list.flatmap(_group)


def expressions(max_leaves: int = 12):
    """Controller and reference expressions (no conjunctions inside references)."""

    def extend(inner):
        refs = st.lists(inner, max_size=3).map(tuple)

        def call(name, bar, hat, r):
            if hat is not None and bar is not None and hat.items == bar.items:
                hat = None
            if bar is None:
                hat = None
            return ast.Call(name, bar, hat, r)

        return st.one_of(
            st.builds(ast.Primitive, st.sampled_from(POTENTIALS), st.none() | effector, st.none() | sensor, refs),
            st.builds(call, st.sampled_from(DEFINED), st.none() | group, st.none() | group, refs),
            st.lists(inner, min_size=2, max_size=3).map(lambda xs: ast.SubjectTo(tuple(xs))),
            st.builds(ast.BinOp, st.sampled_from(["+", "-", "*", "/"]), inner, inner),
            st.builds(ast.PlusMinus, inner, inner),
            st.builds(ast.Neg, inner),
            st.lists(inner, max_size=3).map(lambda xs: ast.Vector(tuple(xs))),
            st.lists(inner, min_size=1, max_size=3).map(lambda xs: ast.RefSet(tuple(xs))),
            st.builds(ast.Func, st.sampled_from(FUNCS), st.lists(inner, max_size=2).map(tuple)),
        )

    leaves = st.one_of(number, st.sampled_from(NAMES).map(ast.Name), sensor,
                       st.builds(ast.Primitive, st.sampled_from(POTENTIALS), effector, sensor, st.just(())))
    return st.recursive(leaves, extend, max_leaves=max_leaves)


def top_level():
    """A run step's expression: a controller, or a conjunction of objectives."""
    e = expressions()
    return st.one_of(e, st.lists(e, min_size=2, max_size=3).map(lambda xs: ast.Conj(tuple(xs))))
