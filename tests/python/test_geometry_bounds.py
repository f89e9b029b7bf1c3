"""The scripts refuse a geometry file the model's loader refuses (scripts/paper/common.py's
Geometry goes through `dual-rotor modal --geometry FILE`), with the loader's message."""
import json
import os
import sys

import pytest

from conftest import BIN, ROOT

sys.path.insert(0, os.path.join(ROOT, "scripts", "paper"))
import common  # noqa: E402


def test_a_shipped_geometry_is_read(tmp_path):
    g = common.Geometry("engine-scale-geometry.json")
    assert g.disc_radius == 0.2331
    assert g.data["discs"][0]["outer_radius_m"] == 0.2331


def test_a_disc_that_cannot_exist_is_refused_with_the_loaders_message(tmp_path):
    with open(os.path.join(ROOT, "data", "engine-scale-geometry.json")) as fh:
        data = json.load(fh)
    d = data["discs"][2]
    d["Ip_kg_m2"] = 3 * d["Id_kg_m2"]
    path = tmp_path / "impossible.json"
    path.write_text(json.dumps(data))
    with pytest.raises(SystemExit) as e:
        common.Geometry(str(path))
    msg = str(e.value)
    assert "disc 3" in msg and "Ip <= 2 Id" in msg and f"Ip = {d['Ip_kg_m2']!r}" in msg, msg
    assert os.path.exists(BIN)
