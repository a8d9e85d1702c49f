"""Regenerate the figures and generated pages of docs/ from the code.

Run from the repository root: ``make docs`` (``python docs/examples/build_docs.py``).
Each example script writes its own figures into docs/figures/ and, where it has
one, its generated page.
"""

from __future__ import annotations

import runpy
import sys
from pathlib import Path

from flexflight.workflows.demo import main as demo_main

DOCS = Path(__file__).resolve().parents[1]
SCRIPTS = (
    ("geri_package_form.py", ["docs/geri-model.md"]),
    ("geri_flutter.py", []),
    ("reduction_figures.py", []),
    ("ws_first_mode.py", []),
    ("alignment_figures.py", []),
    ("goland_flutter.py", []),
    ("panel_aerodynamics.py", []),
    ("hq_figures.py", []),
    ("regional_jet_modes.py", []),
    ("regional_jet_analysis.py", []),
    ("regional_jet_vlm.py", []),  # issue 13: strip against vortex lattice
    ("regional_jet_dlm.py", []),  # issue 13: lag states of the doublet lattice
    ("pilot_figures.py", []),
    ("identification_figures.py", []),
    ("compatibility_figures.py", []),
    ("output_error_figures.py", []),
    ("filter_error_figures.py", []),
    ("state_space_fit_figures.py", []),
    ("wide_body_campaign.py", []),
    ("wide_body_identification.py", []),
    ("mode_buildup_figures.py", []),
    ("example_logs.py", []),
    ("strain_beam_figures.py", []),
    ("nastran_figures.py", []),
    # identification from users' own data (issue 16)
    ("identification_guide_figures.py", []),
    # issue 12: seed 004's elastic-axis study on the NFNS jet (about three minutes)
    ("seed004_figures.py", []),
    # issue 12 (beamstudy): the Pazy wing against UM/NAST (about 10 s); the marched seed 004
    # doublets (seed004_marched_doublets.py) are too slow and are run offline
    ("pazy_static_figure.py", []),
    ("envelope_figures.py", []),  # issue 15: the example studies of docs/envelope.md
    # piloted simulation (issue 14)
    ("piloted_limits.py", []),
    # issue 13 (geripanel): Geri's doublet-lattice p-k on its FEM modes (about two minutes)
    ("geri_panel_flutter.py", []),
    # issue 13 (rigidlags): lags on the rigid-body and control columns (a few minutes loaded)
    ("regional_jet_full_lags.py", []),
    # issue 13 (gustlags): the vertical-gust column and its lags (about two minutes loaded)
    ("regional_jet_gust_lags.py", []),
    # issue 16 item 5: nonlinear filter error, plotted from its saved fit (the fit: --fit)
    ("nonlinear_filter_error_figures.py", []),
    # issue 16 item 5 (fecompiled): its Monte Carlo, plotted from the saved fits (--fit N)
    ("nonlinear_filter_error_montecarlo.py", []),
)


def main() -> None:
    """Demo figures into docs/figures, then every example script in turn."""
    demo_main(["--out", str(DOCS / "figures")])
    for script, arguments in SCRIPTS:
        path = DOCS / "examples" / script
        print(f"running {path.name}", flush=True)
        sys.argv = [str(path), *arguments]
        runpy.run_path(str(path), run_name="__main__")


if __name__ == "__main__":
    main()
