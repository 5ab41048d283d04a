"""Experiments of the thesis run on the simulated Dexter (``cbl experiment``, ``cbl vision trials``).

Each runs checked programs of ``programs/`` with parameters bound through the compiler
(:mod:`cbl.experiments.templates`) and reads its measurements from named steps and objectives
through :class:`cbl.runtime.program.Hooks`:

* :mod:`~cbl.experiments.grasp`, :mod:`~cbl.experiments.grasp_trial`: the sliding-grasp trials of section 4.5;
* :mod:`~cbl.experiments.hold`: grasp, hold and lift (sections 5.2, 7.4.2);
* :mod:`~cbl.experiments.vision_trials`: localize-reach-grasp from vision (sections 7.1-7.2);
* :mod:`~cbl.experiments.lrg_process`: the robot as schema structured learning's process (``cbl learn``);
* :mod:`~cbl.experiments.lrg_learning`: Experiment 7.3, learning localize-reach-grasp (Fig. 7.3, 7.4);
* :mod:`~cbl.experiments.start_pose`, :mod:`~cbl.experiments.opposition`: the set-up's start
  poses and the opposition angle the trials are judged by.
"""
