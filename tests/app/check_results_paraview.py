"""Opens a `triaxial run` folder's results.xdmf and its last membrane .vtu in ParaView (Debian's
pvpython, package python3-paraview) and reads fields back.

  pvpython check_results_paraview.py DIR

- results.xdmf: one time step per snapshot (results.h5's /snapshot_time); at the last, the
  particles block holds every particle of final_packing.csv with its position and `radius`
  (to 1e-15 relative: the same doubles), the contacts block a line per contact, and the
  membrane block (membrane runs) a nodal `contact_pressure` whose mean over the middle half of
  the height is within 3% of the last history row's sigma_radial (check_results_h5.py says why).
- the last membrane_NNNNN.vtu: its field `contact_pressure` averaged over the middle half
  within 3% of the same sigma_radial (the field read 0 everywhere before it had a source).
Exit 0 when all hold, 1 otherwise.
"""
import csv
import glob
import os
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, UpdatePipeline, XDMFReader
from vtk.numpy_interface import dataset_adapter as dsa
import numpy as np

from results_checks import Checks, middle_mean

folder = sys.argv[1]
check = Checks("check_results_paraview.py")


with open(os.path.join(folder, "history.csv")) as f:
    last_row = list(csv.DictReader(f))[-1]
sigma_radial = float(last_row["sigma_radial"])
with open(os.path.join(folder, "final_packing.csv")) as f:
    packing = np.array([[float(p["x"]), float(p["y"]), float(p["z"]), float(p["r"])] for p in csv.DictReader(f)])


reader = XDMFReader(FileNames=[os.path.join(folder, "results.xdmf")])
times = list(reader.TimestepValues)
snapshots = glob.glob(os.path.join(folder, "results_*.h5"))
check(len(times) == len(snapshots), "results.xdmf has %d time steps, %d snapshot files" % (len(times), len(snapshots)))
UpdatePipeline(time=times[-1], proxy=reader)
data = servermanager.Fetch(reader)
blocks = {}
iterator = data.NewIterator()
iterator.InitTraversal()
while not iterator.IsDoneWithTraversal():
    name = iterator.GetCurrentMetaData().Get(data.NAME()).split("[")[0]
    blocks[name] = dsa.WrapDataObject(iterator.GetCurrentDataObject())
    iterator.GoToNextItem()
check("particles" in blocks and "contacts" in blocks, "blocks %s: particles or contacts missing" % sorted(blocks))
particles = blocks.get("particles")
if particles is not None:
    points = np.array(particles.Points)
    radius = np.array(particles.PointData["radius"])
    check(points.shape == (len(packing), 3), "%d particles in ParaView, %d in the packing" % (len(points), len(packing)))
    if points.shape == (len(packing), 3):
        error = max(np.max(np.abs(points - packing[:, :3])), np.max(np.abs(radius - packing[:, 3])))
        check(error <= 1e-15 * np.max(np.abs(packing)), "particles differ from the packing by %.3g m" % error)
pressure_ratio = vtu_ratio = float("nan")
if "membrane" in blocks:
    m = blocks["membrane"]
    pressure_ratio = middle_mean(np.array(m.PointData["contact_pressure"]), np.array(m.Points)[:, 2]) / sigma_radial
    check(abs(pressure_ratio - 1.0) < 0.03, "membrane contact_pressure / sigma_radial = %.4f" % pressure_ratio)
vtus = sorted(glob.glob(os.path.join(folder, "membrane_*.vtu")))
if vtus:
    vtu = OpenDataFile(vtus[-1])
    UpdatePipeline(proxy=vtu)
    grid = dsa.WrapDataObject(servermanager.Fetch(vtu))
    # deal.II writes a cell field as the values of the cell's patch points.
    vtu_ratio = middle_mean(np.array(grid.PointData["contact_pressure"]), np.array(grid.Points)[:, 2]) / sigma_radial
    check(abs(vtu_ratio - 1.0) < 0.03, "%s: contact_pressure / sigma_radial = %.4f" % (os.path.basename(vtus[-1]), vtu_ratio))
check.report("%d time steps, blocks %s; contact pressure / sigma_radial: xdmf %.4f, vtu %.4f"
             % (len(times), sorted(blocks), pressure_ratio, vtu_ratio))
