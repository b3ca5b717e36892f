"""Input files from Python are opened by the command line's rule (regular files only, never
blocking) and a boundary's CRS warns as the command line does."""
import os
import subprocess
import sys
import warnings

import pytest

import tillsim
from conftest import cli

# 0.0015° × 0.001° at 40.03°E, 37.5°N (WGS 84 longitude/latitude, as GeoJSON without a crs is).
PLOT = ('{"type": "FeatureCollection", "features": [{"type": "Feature", "properties": {"name": "plot"}, '
        '"geometry": {"type": "Polygon", "coordinates": [[[40.03, 37.5], [40.0315, 37.5], [40.0315, 37.501], '
        '[40.03, 37.501], [40.03, 37.5]]]}}]}')


def scenario(tmp_path, crs=""):
    (tmp_path / "plot.geojson").write_text(PLOT)
    f = tmp_path / "s.yaml"
    f.write_text("schema_version: 1\nfield: {headland_m: 7, boundary_file: plot.geojson" + (f", crs: '{crs}'" if crs else "") +
                 "}\ntractor: {min_turn_radius_m: 2.65}\nimplement: {width_m: 0.7}\n")
    return f


def test_a_crs_that_scales_the_area_warns_as_the_command_line_does(tmp_path):
    # Web Mercator at 37.5°N scales areas by (1 − e² sin²φ)² / ((1 − e²) cos²φ) = 1.5916 (by hand).
    f = scenario(tmp_path, "EPSG:3857")
    with pytest.warns(UserWarning, match=r"field\.crs: EPSG:3857 scales the field's area by \+59\.2% where it lies"):
        tillsim.load_scenario(f)
    assert "scales the field's area by +59.2%" in cli("validate", f).stderr
    # The field's own UTM zone (the default) says nothing.
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        tillsim.load_scenario(scenario(tmp_path))


def test_a_fifo_as_the_scenario_is_an_input_error_at_once(tmp_path):
    # It blocked for ever, waiting for a writer: a child process under a timeout, so that a return
    # of that bug fails here instead of hanging the suite.
    fifo = tmp_path / "s.yaml"
    os.mkfifo(fifo)
    code = ("import sys, tillsim\n"
            "try:\n    tillsim.load_scenario(sys.argv[1])\n"
            "except tillsim.InputError as e:\n    print(e)\n")
    p = subprocess.run([sys.executable, "-c", code, str(fifo)], capture_output=True, text=True, timeout=60)
    assert p.stdout.strip() == f"{fifo}: cannot open: is a FIFO (named pipe), not a regular file", p.stderr
