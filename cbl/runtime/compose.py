"""Evaluating a plan in one control cycle: eq. 3.5 for primitives, eq. 3.29 for nested
references, eq. 3.30-3.31 for subject-to lists.

Null spaces. A term of a subject-to list is projected into the null space of rows contributed by
every term above it. Each superior contributes, by its ``null_space`` mode:

* ``gradient``: its gradient, one row (eq. 3.30-3.31), taken in joint space, nabla_q phi =
  J^T nabla_x phi, whatever the effector's inverse (:func:`joint_space_gradient`);
* ``task``: its effector Jacobian, all rows (the task null space of task-priority control);
* ``direction``: one row per item of its reference, u_i^T J_i with u_i the unit reference item
  and J_i that item's kinematic Jacobian (items with a zero reference add no row). This is the
  hybrid position/force split of section 4.3.1 without hand-written selection matrices: a force
  term pushing a contact along its normal leaves the subordinate position term the contact's
  tangent plane, whatever the force error is. The gradient row alone (eq. 4.23 read literally)
  vanishes when the force error does, so a position term subject to it pushes straight into
  the surface until the force error is large enough to cancel it (measured: 30 N on the table
  for a 0.5 N guarded move). A guarded force term (eq. 5.13, ``kappa_gm * unit(sigma_f(M))``)
  blocks more: each fingertip that has touched stops, its whole position Jacobian blocked, and
  keeps its force direction after a bounce (:meth:`Evaluator.held_unit`,
  :meth:`Evaluator.direction_rows`).

Default (``Settings.null_space = "auto"``) is the superior effector's own choice:

====================================  ========  ==============================================
superior's effector                   default   why
====================================  ========  ==============================================
tau_p, tau_r, tau_k, tau_p(head)      task      a posture or other subordinate must not move
                                                the superior's contacts at all
tau_gf                                task      the "expanded" null space of section 5.2: the
                                                held object can be moved (eq. 5.9, 5.10)
tau_f                                 direction eq. 4.23-4.24: each contact's force is
                                                controlled along its reference direction
                                                (kappa_f sigma_n, the normal), the position
                                                term moves it only across that direction
tau_m                                 gradient  the moment correction's one row
tau_fr, tau_mr and the x / r forms    gradient  eq. 4.19: the grasp controller's composition
====================================  ========  ==============================================

Choose otherwise with ``Settings.null_space`` (every composition) or per controller with
``Settings.overrides["phi|tau^sigma"].null_space`` (what that superior leaves to its
subordinates); ``cbl run --null-space`` sets the former.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from cbl.errors import RuntimeFailure
from cbl.runtime import guarded
from cbl.runtime import references as R
from cbl.runtime.effectors.base import kinematic_members
from cbl.robot.transforms import norm
from cbl.runtime.linalg import damped_solve, project_out
from cbl.runtime.plan import PlanPrimitive, PlanSubjectTo
from cbl.runtime.sensors.contact import remembered_normal, touching_average
from cbl.runtime.state import once_per_cycle

# A guarded tip's kept normal follows the located one only while the two are within 20 deg
# (Evaluator.held_unit): a tip sliding on a 5 cm roll at 5 cm/s turns its normal 0.3 deg a
# control cycle, and a normal that jumps further is a rebound's misreading, not the surface.
HELD_NORMAL_COS = math.cos(math.radians(20.0))


@dataclass(slots=True)
class Record:
    """One primitive in one cycle.

    Attributes:
        error: |e|, e = reference - sensor (nearest member of a set), domain units.
        gradient: magnitude of what the primitive contributed to its controller's output:
            its own gradient for the top term, the projected one for subordinates [output
            units per second].
        own: magnitude of its own gradient before projection.
    """

    error: float
    gradient: float
    own: float


class Evaluator:
    """Evaluates plan nodes against a :class:`cbl.runtime.state.Cycle`."""

    def __init__(self, settings):
        self.settings = settings
        self._constant: dict = {}  # per-plan constants: constant references, constant Jacobians' inverses
        self._keep: list = []  # the nodes keyed by id() in _constant and _fixed, kept alive
        self._fixed: dict = {}  # id(primitive) -> its reference when the same every cycle
        # guarded force terms: id -> (last cycle's time, item -> held unit normal); see held_unit
        self._held: dict[int, tuple[float, dict]] = {}
        # the contacts of guarded terms that struck this cycle (first touch since the term
        # started): the executor stops the arm where each struck (Executor.joint_command)
        self.struck: set[str] = set()
        # id(primitive or subject-to list) -> its plain evaluation, or None if it is not plain,
        # decided once per plan (see _plain_term, _plain_list)
        self._plain: dict = {}

    # -- references ----------------------------------------------------------------------------
    def reference(self, p: PlanPrimitive, cycle, x: np.ndarray, records: dict) -> np.ndarray:
        fixed = self._fixed.get(id(p))
        if fixed is not None:  # a constant or the neutral reference, made once per plan
            return fixed
        if p.reference is None:
            if p.neutral is None:
                return np.zeros_like(x)
            v = np.asarray(p.neutral, float)  # the middle of the joint ranges
        else:
            v = self._ref(p.reference, cycle, p, x, records)
            if isinstance(v, (R.Candidates, R.Flat)):
                v = v.nearest(x, p.potential.difference)  # eq. 3.5: nearest member of the set
            v = np.asarray(v, float)
            v = np.full_like(x, float(v[0])) if v.size == 1 and x.size > 1 else v
            if not isinstance(p.reference, R.RefConst):
                return v
        v = np.array(v, float)
        v.setflags(write=False)
        self._fixed[id(p)] = v
        self._keep.append(p)  # keyed by id(): kept alive for the plan's life
        return v

    def _ref(self, node, cycle, p, x, records):
        if isinstance(node, R.RefConst):
            v = self._constant.get(id(node))
            if v is None:  # the plan keeps its nodes, so id() names this one for the plan's life
                v = self._constant[id(node)] = np.asarray(node.value, float)
                v.setflags(write=False)
                self._keep.append(node)
            return v
        if isinstance(node, R.RefSensor):
            return node.sensor.read(cycle)
        if isinstance(node, R.RefController):  # eq. 3.29
            y, _ = self.output(node.node, cycle, None, records)
            return p.potential.retract(x, self.settings.nested_horizon_s * y)
        if isinstance(node, R.RefOp):
            floor = R.unit_floor(node.args[0], self.settings) if node.op == "unit" else 1e-12
            v = R.apply_op(node.op, [self._ref(a, cycle, p, x, records) for a in node.args], floor)
            return self.held_unit(p, node, cycle, v) if floor > 1e-12 and isinstance(v, np.ndarray) else v
        if isinstance(node, R.RefSet):
            members: list[np.ndarray] = []
            for m in node.members:
                v = self._ref(m, cycle, p, x, records)
                members += v.members if isinstance(v, R.Candidates) else [np.asarray(v, float)]
            return R.Candidates(members)
        if isinstance(node, R.RefCone):
            axis = self._ref(node.axis, cycle, p, x, records)
            angle = float(np.asarray(self._ref(node.angle, cycle, p, x, records)).reshape(-1)[0])
            return R.Cone(np.asarray(axis, float), angle)
        if isinstance(node, R.RefFlat):
            point = np.asarray(self._ref(node.point, cycle, p, x, records), float).reshape(3)
            d = self._ref(node.direction, cycle, p, x, records)
            dirs = d.directions if isinstance(d, R.Cone) else np.asarray(d, float).reshape(1, 3)
            return R.Flat(node.shape, point, dirs)
        raise RuntimeFailure(f"unknown reference node {type(node).__name__}", p.span)

    # -- errors --------------------------------------------------------------------------------
    def error(self, p: PlanPrimitive, cycle, records: dict) -> np.ndarray:
        """e = x_ref - sigma (eq. 3.5); NaN where the sensor has no value."""
        x = p.sensor.read(cycle)
        e = p.potential.difference(self.reference(p, cycle, x, records), x)
        return e if self._has_value(p, cycle) else np.full_like(e, np.nan)

    @staticmethod
    def _has_value(p: PlanPrimitive, cycle) -> bool:
        """Whether the primitive's sensor has a value now (a residual over a contact that
        touches nothing has none)."""
        sensor = p.sensor
        if sensor.always_has_value:
            return True
        has = cycle.cache.get(sensor.has_value_key)
        if has is None:
            has = cycle.cache[sensor.has_value_key] = bool(sensor.impl.has_value(cycle, sensor.resources))
        return has

    # -- outputs -------------------------------------------------------------------------------
    def primitive(self, p: PlanPrimitive, cycle, mask, records: dict):
        """nabla_y phi = tau^+ nabla_x phi(x_ref - sigma) (eq. 3.5); returns it and tau."""
        plain = self._plain.get(id(p))
        if plain is not None and mask is None:
            return plain(cycle, records)
        x = p.sensor.read(cycle)
        ref = self.reference(p, cycle, x, records)
        e = p.potential.difference(ref, x)
        grad = p.potential.gradient(e, p.gain)
        shared = self.member_shares(p, cycle, mask, ref) if p.shares_members else None
        j = None  # a force shared among members, in the direction null space, needs no J
        if shared is None or p.null_space == "task":
            j = p.effector.masked_jacobian(cycle, mask) if mask is not None and p.actuated \
                else p.effector.jacobian(cycle)
        if shared is not None:
            y = shared
        elif p.inverse == "transpose" and self.guards_tips(p):  # eq. 5.13
            s = self.settings
            y = guarded.force_output(cycle, p, mask, j, grad, ref, s.guarded_reapproach_m_s,
                                     s.damping, s.singular_value_threshold)
        elif p.inverse == "transpose":
            y = j.T @ grad
        elif p.effector.impl.constant and (mask is None or not p.actuated):
            y = self.constant_inverse(p, j) @ grad
        else:
            s = self.settings
            y = damped_solve(j, grad, s.damping, s.singular_value_threshold)
        n = norm(y)
        if not math.isfinite(n):  # |y| is NaN or infinite exactly when some entry is
            raise non_finite(p)
        error = norm(e) if p.sensor.always_has_value or self._has_value(p, cycle) else math.nan
        records[id(p)] = (p, Record(error, n, n))
        if p.null_space == "direction":
            return y, self.direction_rows(p, cycle, mask, ref)
        if p.null_space == "gradient":
            return y, joint_space_gradient(y, j, grad, shared is None and p.inverse != "transpose")
        if mask is None and id(p) not in self._plain:  # decided on the first cycle with no DOF locked
            plain = shared is None and p.inverse != "transpose" and p.sensor.always_has_value and id(p) in self._fixed
            self._plain[id(p)] = self._plain_term(p) if plain else None
            self._keep.append(p)  # keyed by id(): kept alive for the plan's life
        return y, j

    def _plain_term(self, p: PlanPrimitive):
        """The evaluation of a plain term, with every choice :meth:`primitive` makes by the
        term's kind made once: a pseudo-inverse (or constant) effector in the task null space,
        a reference that is the same every cycle, a sensor that always has a value, no member
        shares. Per cycle it runs :meth:`primitive`'s operations for that kind in the same order
        (the same bits) without its tests; a cycle with locked DOFs takes the general path.
        The reach, the chain and the posture terms of every step are plain (eq. 3.5, 3.9)."""
        read, jacobian = p.sensor.read, p.effector.jacobian
        difference, gradient, gain = p.potential.difference, p.potential.gradient, p.gain
        ref = self._fixed[id(p)]
        damping, threshold = self.settings.damping, self.settings.singular_value_threshold
        key = id(p)
        # a constant effector's J^#, which the general path made at the term's first cycle
        inverse = self.constant_inverse(p, p.effector.jacobian(None)) if p.effector.impl.constant else None

        def run(cycle, records: dict):
            x = read(cycle)
            e = difference(ref, x)
            grad = gradient(e, gain)
            j = jacobian(cycle)
            y = inverse @ grad if inverse is not None else damped_solve(j, grad, damping, threshold)
            n = norm(y)
            if not math.isfinite(n):
                raise non_finite(p)
            records[key] = (p, Record(norm(e), n, n))
            return y, j

        return run

    def constant_inverse(self, p: PlanPrimitive, j: np.ndarray) -> np.ndarray:
        """J^# of an effector whose Jacobian never changes (a joint selection), computed once:
        J^T (J J^T + lambda^2 I)^-1 (eq. 3.9), the matrix form of :func:`damped_solve`."""
        key = ("inverse", p.effector.text)
        inv = self._constant.get(key)
        if inv is None:
            s = self.settings
            inv = self._constant[key] = damped_solve(j, np.eye(j.shape[0]), s.damping, s.singular_value_threshold)
        return inv

    def member_shares(self, p: PlanPrimitive, cycle, mask, ref: np.ndarray):
        """A force term on a virtual contact, mapped by the transpose, gives each physical
        member l its share of the reference: sum_l (K_j^-1 J_l)^T grad(w_l ref_i - f_l).

        Its error is the virtual finger's net force against the reference (the average
        Jacobian of eq. 4.34 applied to it would let one member carry the whole force while
        the other stays off the surface: measured on the towel roll, r3 never touched). With
        members sharing by their weights, every member presses and the net is the reference.
        None when no resource is virtual or the transforms have no members."""
        if not p.shares_members:
            return None
        eff, sen = p.effector, p.sensor
        blocks = eff.impl.member_blocks(cycle, eff.resources)
        if blocks is None:
            return None
        leaf = sen.impl.leaf
        items = np.asarray(ref, float).reshape(len(eff.resources), -1)
        y = np.zeros(cycle.robot.n)
        for r, item, members in zip(eff.resources, items, blocks):
            for (name, w), jl in zip(r.leaves, members):
                e = p.potential.difference(w * self.member_item(cycle, r, name, item),
                                           np.asarray(leaf(cycle, name), float))
                jl = jl * mask if mask is not None and p.actuated else jl
                y = y + jl.T @ p.potential.gradient(e, p.gain)
        return y

    @staticmethod
    def member_item(cycle, r, name: str, item: np.ndarray) -> np.ndarray:
        """What one member of virtual contact ``r`` is asked for when the virtual finger's
        reference is ``item``: a push along the virtual finger's normal (kappa sigma_n, the unit
        average of its members' normals, eq. 4.32) is a push of the same size along the
        member's own (remembered) normal; any other reference is shared as it is.

        Pushing every member along the average normal drives each one sideways on a curved
        surface: measured on the towel roll, r3 slid around the roll away from r2 and lost
        contact, and once off the surface it was pushed along r2's normal, past the roll."""
        if len(r.leaves) == 1 or item.size != 3:
            return item
        # the force term's outputs and its direction rows ask for the same items each cycle
        return once_per_cycle(cycle, ("member_item", r.leaves, name, item.tobytes()),
                              Evaluator._member_item, r, name, item)

    @staticmethod
    def _member_item(cycle, r, name: str, item: np.ndarray) -> np.ndarray:
        size = norm(item)
        virtual = touching_average(cycle, r)[1]
        own = remembered_normal(cycle, name)
        if size < 1e-9 or norm(own) < 1e-9 or norm(virtual) < 1e-9 \
                or abs(float(item @ virtual)) < 0.99 * size * norm(virtual):
            return item
        return np.sign(float(item @ virtual)) * size * own

    def direction_rows(self, p: PlanPrimitive, cycle, mask, ref: np.ndarray) -> np.ndarray:
        """u_i^T J_l per item i of the reference and per physical member l of its resource (see
        the module docstring); a zero row if every item's reference is zero.

        A virtual contact's members each get the row: blocking only its average (eq. 4.34)
        leaves the subordinate free to open one member while closing the other, so a member
        that lost contact drifts away from the surface (measured: F2 opened 4 cm while F1 kept
        r23's average on the towel roll).

        A guarded force term (:meth:`held_unit`) blocks the member's whole position Jacobian
        instead: the guarded move stops a tip that has touched (eq. 5.13), the force term alone
        moving it along its normal. Blocking only the normal still let the position term, aimed
        far inside the surface, press the tips (measured, palm down on the table aimed 25 cm
        below it, the normal kept after bounces: one tip at 0.3-6 N, median 0.5 N, 95th
        percentile 3.1 N, over 2 s; with the whole Jacobian blocked, medians of 0.01-0.72 N from
        100 ms after first contact, re-strikes after bounces of up to 3.6 N, and every tip at
        0.50 N at the end, tests/grasp/test_guarded_move.py)."""
        eff = p.effector
        blocks = kinematic_members(eff.impl, cycle, eff.resources)
        items = np.asarray(ref, float).reshape(-1, 3)
        guarded = id(p) in self._held  # held_unit has evaluated this term's reference
        rows = []
        for r, u, leaves in zip(eff.resources, items, blocks):
            n = norm(u)
            if n > 1e-9:
                for (name, _), j in zip(r.leaves, leaves):
                    v = self.member_item(cycle, r, name, u) if len(r.leaves) > 1 else u
                    u_l = v / max(norm(v), 1e-12)
                    j = np.asarray(j, float)
                    if mask is not None and p.actuated:
                        j = j * mask
                    rows.append(j if guarded else (u_l @ j)[None, :])
        return np.concatenate(rows) if rows else np.zeros((1, cycle.robot.n))  # np.vstack's rows

    def guards_tips(self, p: PlanPrimitive) -> bool:
        """Whether ``p`` is a guarded force term (:meth:`held_unit` evaluated its reference) over
        single fingertips: the terms :mod:`cbl.runtime.guarded`'s rules apply to."""
        return id(p) in self._held and guarded.single_tips(p)

    def held_unit(self, p: PlanPrimitive, node: R.RefOp, cycle, v: np.ndarray) -> np.ndarray:
        """``unit(sigma_f(M))`` (eq. 5.13's guarded move) for a term that runs on: an item whose
        load cell reads under the contact threshold takes the located contact normal it last had
        above it since the term started, a normal that jumped more than 20 deg from the kept one
        left out (``HELD_NORMAL_COS``); none if it has not touched. A single fingertip that has
        touched takes that normal while it touches too, instead of its force's direction.

        While touching: friction tilts a tip's force off the surface normal, within its cone,
        and with the force's own direction as the reference the transpose of the tips' errors,
        summed over the arm joints they share, cancelled with the forces unequal (measured on
        the table, 8 starts 3-12 cm high: 2 stalled with one tip at 0.26-0.30 N and another at
        0.68 N). Along the normal, which friction does not tilt, all 8 converge with every tip
        within 0.08 N of kappa_gm. A virtual contact keeps its force's direction: its
        members share the force (``member_shares``), and their averaged normal is none of theirs.

        A tip that strikes a surface bounces off, and its load cell then reads nothing. With no
        direction the force term asked for no force and its direction row
        (:meth:`direction_rows`) vanished, so the position term drove the tip back in at full
        speed and it chattered against the surface (measured on the table from 5 cm above, aimed
        25 cm below: 33 N impacts, then one tip at 0.3-10 N, median 7 N, for 2 s against
        kappa_gm = 0.5 N). With the direction kept, the position term never again pushes a tip
        that has touched along its normal, and the force term brings it back to kappa_gm. The
        located normal, not the force's direction, is kept: in the millisecond a tip leaves the
        surface its load cell reads its own rebound (measured: directions up to 70 deg off the
        table's normal, some pointing away from it). While a tip rebounds its located normal
        jumps too (measured on the table: (-1, 0.03, -0.02) 30 ms after the first touch); with
        that kept, one tip stayed off the table (median 0 N) and the step stalled, and with the
        jumps left out it converges with every tip at 0.50 N (tests/grasp/test_guarded_move.py).
        Keeping the first touch's normal instead converged on the table too, but on the beach
        ball, whose normal turns under the hand, the right hand's contact bit never settled
        (tests/bimanual/test_controllers.py)."""
        t = cycle.time_s
        seen, held = self._held.get(id(p), (None, {}))
        if seen is None or t < seen or t - seen > 1.5 * self.settings.control_period_s:
            held, seen = {}, None  # a new step, or the term resumed after a break
        running = seen is not None and t > seen  # not the term's first cycle, nor this cycle again
        self._held[id(p)] = (t, held)
        resources = node.args[0].sensor.resources
        items = np.asarray(v, float).reshape(-1, 3).copy()
        if len(items) != len(resources):
            return v
        for i, (u, r) in enumerate(zip(items, resources)):
            if float(np.linalg.norm(u)) > 0.0:
                n = touching_average(cycle, r)[1]
                size = float(np.linalg.norm(n))
                if size > 1e-9 and (i not in held or float(held[i] @ n) >= HELD_NORMAL_COS * size):
                    if i not in held and running and len(r.leaves) == 1:
                        self.struck.add(r.leaves[0][0])
                    held[i] = n / size
                if i in held and len(r.leaves) == 1:
                    items[i] = held[i]  # along the surface's normal, not friction's tilt of it
            elif i in held:
                items[i] = held[i]
        return items.reshape(-1)

    def output(self, node, cycle, mask, records: dict):
        """The node's output in its output space, and the rows it blocks for subordinates."""
        if isinstance(node, PlanPrimitive):
            return self.primitive(node, cycle, mask, records)
        return self.subject_to(node, cycle, mask, records)

    def subject_to(self, node: PlanSubjectTo, cycle, mask, records: dict):
        """eq. 3.30: y = g_1 + N(g_1^T) g_2 + N([g_1^T; g_2^T]) g_3 + ..., highest priority
        first; rows are gradients or effector Jacobians by each superior's mode. Returns the
        output and None: lowering flattens nested lists, so a subject-to list is never a term
        whose rows another term is projected off."""
        thr = self.settings.singular_value_threshold
        plain = self._plain.get(id(node))
        if plain is not None and mask is None:
            return self._plain_list(plain, cycle, records, thr), None
        last = len(node.terms) - 1
        total = rows = None
        tips: list[np.ndarray] = []  # the tips of guarded force terms above (guarded.cap_speed)
        for i, term in enumerate(node.terms):
            y, blocked = self.output(term, cycle, mask, records)
            if rows is None:
                total = y + 0.0  # 0 + y, as a sum started from zeros (-0.0 becomes 0.0)
            else:
                c = project_out(rows, y, thr)
                if tips:
                    c = guarded.cap_speed(c, tips, self.settings.guarded_approach_m_s)
                if isinstance(term, PlanPrimitive):
                    records[id(term)][1].gradient = norm(c)
                total = total + c
            if i < last:
                rows = blocked if rows is None else np.concatenate((rows, blocked))
                if isinstance(term, PlanPrimitive) and self.guards_tips(term):
                    tips += guarded.tip_jacobians(cycle, term, mask)
        if mask is None and id(node) not in self._plain:  # its terms were decided in this pass
            plain = all(self._plain.get(id(t)) is not None for t in node.terms)
            self._plain[id(node)] = tuple((self._plain[id(t)], id(t)) for t in node.terms) if plain else None
            self._keep.append(node)  # keyed by id(): kept alive for the plan's life
        return total, None

    @staticmethod
    def _plain_list(terms: tuple, cycle, records: dict, thr: float) -> np.ndarray:
        """eq. 3.30 over plain terms only (:meth:`_plain_term`): :meth:`subject_to`'s
        operations for them in the same order, without its tests (no guarded term, no
        speed cap)."""
        (first, _), *rest = terms
        y, rows = first(cycle, records)
        total = y + 0.0
        last = len(rest) - 1
        for i, (run, key) in enumerate(rest):
            y, j = run(cycle, records)
            c = project_out(rows, y, thr)
            records[key][1].gradient = norm(c)
            total = total + c
            if i < last:
                rows = np.concatenate((rows, j))
        return total


def non_finite(p: PlanPrimitive) -> RuntimeFailure:
    """The failure of a primitive whose output is NaN or infinite."""
    return RuntimeFailure(f"controller {p.text} produced a non-finite gradient (objective {p.ident})",
                          p.span, code="non-finite", hint="a sensor returned NaN or a reference is degenerate")


def joint_space_gradient(y: np.ndarray, j: np.ndarray, grad: np.ndarray, inverted: bool) -> np.ndarray:
    """The row a ``gradient``-mode superior blocks for its subordinates (eq. 3.30-3.31): its
    potential's gradient in joint space, nabla_q phi = J^T nabla_x phi, as a 1 x n array.

    A subordinate projected off this row changes the superior's potential by nothing to first
    order, so priority holds. For a transpose effector (and a force shared among a virtual
    contact's members, a sum of transposes) the output ``y`` is that gradient already. For a
    pseudo-inverse effector it is not: its output J^# nabla_x phi points elsewhere, and a
    subordinate projected off that output takes up to 47% (two levels) or 64% (three levels) of
    a superior's first-order progress on 40 seeded random arm configurations
    (``tests/runtime/test_null_space_priority.py``); projected off J^T nabla_x phi, none."""
    return (j.T @ grad if inverted else y)[None, :]
