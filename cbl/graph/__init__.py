"""Pictures of controllers and runs: a small graph model, DOT text, and PNG/SVG drawn with
matplotlib (no Graphviz needed; ``dot`` is used for the layout where it is installed).

- :mod:`cbl.graph.model`: nodes and edges (frozen records);
- :mod:`cbl.graph.controller`: a checked controller's composition as a tree;
- :mod:`cbl.graph.transitions`: the controller-state transitions of recorded runs (Fig. 5.4);
- :mod:`cbl.graph.dot`: DOT text;
- :mod:`cbl.graph.draw`: layout and drawing.
"""
