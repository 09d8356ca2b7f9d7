"""The build's kernel settings (``_ext/book_kernels.py``): no stall after a cell that shows into an
ipywidgets ``Output``, and kernels on Unix sockets.

Without the extension, about one such cell in thirty waits for the whole cell timeout after its reply has
already arrived (nbclient's echo of the widget's outputs, sent on the shell socket as the reply comes in,
uses up the socket's wake-up): 100 cells here then take a few timeouts instead of a second or two.
"""

from __future__ import annotations

import importlib.util
import time
from pathlib import Path

import nbclient
import nbformat
import yaml

ROOT = Path(__file__).resolve().parents[1]
TIMEOUT = 10  # per cell; a stalled cell takes exactly this long
N_CELLS = 100


def load_book_kernels():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location("book_kernels", ROOT / "_ext" / "book_kernels.py")
    module = importlib.util.module_from_spec(spec)  # type: ignore[arg-type]
    spec.loader.exec_module(module)  # type: ignore[union-attr]
    return module


def test_the_build_loads_the_extension():
    sphinx = yaml.safe_load((ROOT / "_config.yml").read_text())["sphinx"]
    assert "book_kernels" in sphinx["config"]["extensions"]
    assert sphinx["local_extensions"]["book_kernels"] == "_ext"


def test_output_widget_cells_do_not_wait_for_the_timeout():
    load_book_kernels().apply()
    cells = [
        "import ipykernel.kernelapp, ipywidgets as w\nfrom IPython.display import clear_output, display\n"
        "out = w.Output()\nprint(ipykernel.kernelapp.IPKernelApp.instance().transport)",
        *(f"with out:\n    clear_output(wait=True)\n    display({i})" for i in range(N_CELLS)),
    ]
    nb = nbformat.v4.new_notebook(
        cells=[nbformat.v4.new_code_cell(c) for c in cells],
        metadata={"kernelspec": {"name": "python3", "display_name": "Python 3", "language": "python"}},
    )
    started: dict[int, float] = {}
    took: dict[int, float] = {}

    def on_execute(cell, cell_index):  # type: ignore[no-untyped-def]
        started[cell_index] = time.monotonic()

    def on_executed(cell, cell_index, execute_reply):  # type: ignore[no-untyped-def]
        took[cell_index] = time.monotonic() - started[cell_index]

    nbclient.execute(nb, timeout=TIMEOUT, on_cell_execute=on_execute, on_cell_executed=on_executed)
    assert nb.cells[0].outputs[0].text.strip() == "ipc"
    assert len(took) == N_CELLS + 1
    slowest = max(took, key=took.__getitem__)
    assert took[slowest] < 0.8 * TIMEOUT, f"cell {slowest} took {took[slowest]:.1f} s (timeout {TIMEOUT} s)"
