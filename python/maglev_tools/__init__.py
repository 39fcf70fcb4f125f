"""maglev_tools: the MaglevBridge and GroundMotion FMUs (FMI 2.0 and 3.0) with the Python tools
around them: `simulate` (one call, input derivatives included), `fmu_path`, the record readers
(`records`), the study runner (`runner`), the paper's studies (`paper_studies`), the LP bound
(`lp_bound`) and the Dask sweeps (`sweep`); the command line is `maglev-bridge`."""

__version__ = "0.1.0"  # the crates' version (workspace Cargo.toml): the FMUs inside are that build

from .fmus import fmu_path  # noqa: E402
from .runner import Contact  # noqa: E402
from .simulation import SimulationStopped, simulate  # noqa: E402

__all__ = ["Contact", "SimulationStopped", "__version__", "fmu_path", "simulate"]
