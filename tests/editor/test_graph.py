"""``cbl graph``: DOT that parses with the expected nodes and edges for a shipped program, a
controller and a recorded run, and pictures written without Graphviz."""

from __future__ import annotations

import json
from pathlib import Path

import pydot

from cbl.compiler.api import check_expr, check_source
from cbl.graph.controller import controller_graph, program_graph
from cbl.graph.dot import to_dot
from cbl.graph.transitions import START, transition_counts, transition_graph
from cbl.runtime.result import RunResult
from tests.cli import cbl

ROOT = Path(__file__).resolve().parents[2]
RUN = Path(__file__).parent / "data" / "sliding_grasp_result.json"


def _parse(dot: str) -> pydot.Dot:
    [graph] = pydot.graph_from_dot_data(dot)
    return graph


def _nodes(g: pydot.Dot) -> list[pydot.Node]:
    """The graph's nodes (pydot lists the default-attribute statements as nodes too)."""
    return [n for n in g.get_nodes() if n.get_name() not in ("node", "edge", "graph")]


def _labels(g: pydot.Dot) -> list[str]:
    return [n.get_label().strip('"').replace("\\n", "\n") for n in _nodes(g)]


def test_program_graph_has_a_tree_per_step():
    """The sliding-grasp program draws as one tree: a node per run step (with its line), the
    defined controllers expanding into their bodies, one edge less than nodes."""
    text = (ROOT / "programs" / "sliding_grasp.cbl").read_text()
    result = check_source(text, "programs/sliding_grasp.cbl")
    g = _parse(to_dot(program_graph(result, "sliding_grasp.cbl")))
    labels = _labels(g)
    steps = [lbl for lbl in labels if lbl.startswith("step ")]
    assert [s.split("\n")[0] for s in steps] == [f"step {i + 1} (line {st.source.span.line})"
                                                 for i, st in enumerate(result.steps)]
    assert any(lbl.startswith("pi_sgx\n") for lbl in labels)
    assert any(lbl.startswith("phi_fr | tau_frx(r1, r23) ^ sigma_fr(r1, r23)") for lbl in labels)
    assert len(g.get_edges()) == len(_nodes(g)) - 1
    assert sum(1 for e in g.get_edges() if e.get_label() == '"expands to"') == 4  # pi_gm, pi_sgx, pi_s, pi_gx


def test_subject_to_levels_and_nested_references():
    """A two-level subject-to shows both levels with their priority, each primitive's types,
    and the reach's references down to the vision sensors."""
    r = check_expr("pi_rmaj3|(r1, r2, r3)(pi / 2) <| pi_pmaj|({r1, r2, r3})(0.5)")
    g = _parse(to_dot(controller_graph(r.typed, "reach")))
    labels = _labels(g)
    assert labels[0] == "◁ subject-to (2 levels)\noutputs Joint"
    root = _nodes(g)[0].get_name()
    from_root = sorted(e.get_label().strip('"') for e in g.get_edges() if e.get_source() == root)
    assert from_root == ["highest priority", "priority 1"]
    assert "phi_p | tau_p({r1, r2, r3}) ^ sigma_p({r1, r2, r3})\nPosition[1] -> Joint" in labels
    assert any(lbl.startswith("sigma_maj3(cam_l, cam_r)") for lbl in labels)


def test_run_transitions_count_repeated_runs():
    """A recorded run's states become nodes from start through each step's bits, and two copies
    of the run double every edge's count."""
    run = RunResult.model_validate_json(RUN.read_text())
    counts = transition_counts([run, run])
    assert set(counts.values()) == {2}
    assert next(iter(counts))[0] == START
    g = _parse(to_dot(transition_graph([run, run])))
    labels = _labels(g)
    assert labels[0] == START
    assert [lbl.split("\n")[0] for lbl in labels[1:]] == list(dict.fromkeys(s.state_bits for s in run.steps))
    assert len(g.get_edges()) == len(run.steps)
    assert all(e.get_label().strip('"').endswith("(x2)") for e in g.get_edges())
    assert "grasped" in labels[-1]


def _cbl(*args, cwd=ROOT):
    return cbl("graph", *args, cwd=cwd)


def test_cli_writes_png_svg_and_dot_without_graphviz(tmp_path):
    """`cbl graph --layout matplotlib` writes a PNG and an SVG with the DOT beside each; DOT alone
    goes to stdout."""
    for name in ("reach.png", "reach.svg"):
        out = tmp_path / name
        p = _cbl("--expr", "pi_sgx|(r1, r23)", "--out", out, "--layout", "matplotlib")
        assert p.returncode == 0, p.stderr
        data = out.read_bytes()
        assert data.startswith(b"\x89PNG") if name.endswith(".png") else b"<svg" in data[:2000]
        assert _parse(out.with_suffix(".dot").read_text())
    p = _cbl("--run", RUN)
    assert p.returncode == 0 and _parse(p.stdout).get_name().strip('"') == "controller-state transitions"


def test_cli_reads_a_folder_of_run_folders(tmp_path):
    """`--run DIR` with no result.json in DIR reads each subfolder's (the trials of cbl bimanual
    explore): two copies of a run draw with every edge counted twice; a folder with neither is a
    usage error."""
    for name in ("trial_001", "trial_002"):
        (tmp_path / name).mkdir()
        (tmp_path / name / "result.json").write_text(RUN.read_text())
    (tmp_path / "experience.json").write_text("{}")  # what else such a folder holds is not read
    p = _cbl("--run", tmp_path)
    assert p.returncode == 0, p.stderr
    assert all(e.get_label().strip('"').endswith("(x2)") for e in _parse(p.stdout).get_edges())
    empty = tmp_path / "empty"
    empty.mkdir()
    p = _cbl("--run", empty)
    assert p.returncode == 2 and "no result.json" in p.stderr and "Traceback" not in p.stderr


def test_cli_reports_bad_input_without_a_traceback(tmp_path):
    """An ill-typed controller gives the checker's diagnostic (exit 1); a file that is not a run
    result names its fields (exit 2)."""
    p = _cbl("--expr", "phi_p|tau_p(r1)^sigma_f(r1)")
    assert p.returncode == 1 and "sensor-mismatch" in p.stdout and "Traceback" not in p.stderr
    bad = tmp_path / "result.json"
    bad.write_text(json.dumps({"program": "x"}))
    p = _cbl("--run", bad)
    assert p.returncode == 2 and "not a cbl run result" in p.stderr and "Traceback" not in p.stderr


def test_schema_graph_is_the_thesis_figure_6_2():
    """S_lrg draws as Fig. 6.2: four abstract states from 000 to the absorbing 111 (doubled), one
    arrow per policy entry to the state T' expects, labelled with its class."""
    from cbl.graph.schema import schema_graph

    text = (ROOT / "schemas" / "localize_reach_grasp.cbl").read_text()
    schema = check_source(text, "schemas/localize_reach_grasp.cbl").schemas["S_lrg"]
    g = _parse(to_dot(schema_graph(schema)))
    nodes = {n.get_label().strip('"').split("\\n")[0]: n for n in _nodes(g)}
    assert set(nodes) == {"000", "001", "011", "111"}
    assert nodes["111"].get_shape() == "doublecircle" and nodes["000"].get_shape() == "circle"
    names = {n.get_name(): k for k, n in nodes.items()}
    edges = {(names[e.get_source()], names[e.get_destination()]): e.get_label().strip('"') for e in g.get_edges()}
    assert set(edges) == {("000", "001"), ("001", "011"), ("011", "111")}
    assert edges[("001", "011")].startswith("reach (")
