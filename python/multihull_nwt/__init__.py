"""multihull_nwt: the 2D fully nonlinear BEM wave tank with Simbody multihulls, from Python.

    import multihull_nwt as nwt
    sc = nwt.load_scenario("data/catamaran.yaml", set={"wavemaker.frequency": 0.8})
    run = nwt.run(sc, out="runs/cat08", force=True)
    run.bodies["hull_port.roll"].plot()

Scenarios (load_scenario, Scenario), runs (run, Simulation), sweeps (sweep: the cases
in parallel), results (open_run, open_sweep), dry modes (modes), the static equilibrium (statics); errors InputError and RunError. Units are SI
(docs/scenario.md); see docs/python.md.
"""

from ._errors import InputError, RunError
from ._results import Run, Snapshot, Sweep, open_run, open_sweep
from ._run import Simulation, read_checkpoint, run
from ._scenario import Scenario, load_scenario, modes, scenario_from_yaml, statics
from ._sweep import sweep
from ._version import __version__

__all__ = ["InputError", "RunError", "Run", "Snapshot", "Sweep", "open_run", "open_sweep", "Simulation",
           "read_checkpoint", "run", "sweep", "Scenario", "load_scenario", "modes", "scenario_from_yaml", "statics"]
