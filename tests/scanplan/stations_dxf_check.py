"""stations.dxf read back by ezdxf (an independent DXF reader): a layer SCAN_STATIONS holding one
POINT per station of stations.csv, and a number (TEXT) beside each.
Usage: stations_dxf_check.py SCANFORGE_BIN PLAN_JSON"""
import csv
import subprocess
import sys
import tempfile

import ezdxf


def main():
    bin_path, plan = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory() as out:
        subprocess.run([bin_path, "scanplan", "--plan=" + plan, "--out=" + out, "--lines_per_m2=20"],
                       check=True, stdout=subprocess.DEVNULL)
        with open(out + "/stations.csv") as f:
            stations = list(csv.DictReader(f))
        doc = ezdxf.readfile(out + "/stations.dxf")
        assert "SCAN_STATIONS" in doc.layers, "no layer SCAN_STATIONS"
        points = [e for e in doc.modelspace().query("POINT") if e.dxf.layer == "SCAN_STATIONS"]
        texts = [e for e in doc.modelspace().query("TEXT") if e.dxf.layer == "SCAN_STATIONS"]
        assert len(stations) > 0, "no station planned"
        assert len(points) == len(stations), f"{len(points)} points for {len(stations)} stations"
        assert sorted(t.dxf.text for t in texts) == sorted(s["order"] for s in stations), "numbers"
        for p, s in zip(points, stations):
            assert abs(p.dxf.location.x - float(s["x"])) < 1e-6, "x"
            assert abs(p.dxf.location.y - float(s["y"])) < 1e-6, "y"
    print(f"stations.dxf: {len(points)} points on SCAN_STATIONS")


if __name__ == "__main__":
    main()
