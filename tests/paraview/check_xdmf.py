"""Open an IndentLab run's XDMF sidecar with ParaView's XDMF reader and check
what ParaView sees against the HDF5 file itself (read with h5py): the time
steps, the points (nx * ny, x along X, the depth y along Y), and every
snapshot array at every time, value for value. The run must exercise the
snapshot compressor's own paths: some chunk starts with a plane in stored
blocks and some with planes in the zero-run block (chunk_blocks.py reads the
chunks' leading blocks by RFC 1951 alone), each holding exactly the leading
byte planes of HDF5's shuffle of the values h5py reads; ParaView must read
those snapshots, like every other, value for value.

    pvpython check_xdmf.py RUN.h5          (RUN.xdmf beside it)

Run by scripts/paraview_check.sh, the last step of CI. The reader is
ParaView's "XDMF Reader" (XDMFReader). ParaView 5.11's Xdmf3 readers
(Xdmf3ReaderS/T) open the file and its time steps but skip the hyperslab
attributes ("Skipping unrecognized array type [None]"): pick "XDMF Reader"
when ParaView asks which reader to use.
"""
import os
import sys

import h5py
import numpy as np
from paraview import servermanager as sm
from paraview.simple import XDMFReader
from vtkmodules.util.numpy_support import vtk_to_numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from chunk_blocks import raw_blocks, shuffled  # noqa: E402


def fail(msg):
    print("paraview: " + msg, file=sys.stderr)
    sys.exit(1)


h5_path = sys.argv[1]
xdmf_path = os.path.splitext(h5_path)[0] + ".xdmf"
f = h5py.File(h5_path, "r")
x, y, t = f["grid/x"][:], f["grid/y"][:], f["snapshots/t"][:]
fields = sorted(k for k in f["snapshots"] if k != "t")
nx, ny = len(x), len(y)
if len(t) < 2 or not fields:
    fail("the run file has no snapshots to check")

# Which of the compressor's paths made each chunk (snapshot k of a field is
# chunk (k, 0, 0)): the leading raw blocks must hold whole leading planes.
paths = {"stored": [], "zero-run": []}
for name in fields:
    d = f["snapshots/" + name]
    for k in range(len(t)):
        _, chunk = d.id.read_direct_chunk((k, 0, 0))
        blocks = raw_blocks(chunk)
        payload = b"".join(p for _, p in blocks)
        planes = shuffled(d[k].ravel())
        if len(payload) % d[k].size or not planes.startswith(payload):
            fail("%s, snapshot %d: its leading raw blocks (%s) are not its leading byte planes"
                 % (name, k, ", ".join("%s %d bytes" % (kind, len(p)) for kind, p in blocks)))
        for kind in {kind for kind, _ in blocks}:
            paths[kind].append("%s[%d]" % (name, k))
for kind, chunks in paths.items():
    if not chunks:
        fail("no snapshot chunk holds a %s block: the run does not exercise that path" % kind)

reader = XDMFReader(FileNames=[xdmf_path])
reader.UpdatePipelineInformation()
times = list(reader.TimestepValues)
if len(times) != len(t) or np.max(np.abs(np.array(times) - t)) > 1e-12:
    fail("time steps %s, the file has %s" % (times, list(t)))

for k, tk in enumerate(times):
    reader.UpdatePipeline(tk)
    data = sm.Fetch(reader)
    if data.IsA("vtkMultiBlockDataSet"):
        data = data.GetBlock(0)
    if data.GetNumberOfPoints() != nx * ny:
        fail("t = %g: %d points, the grid has %d x %d" % (tk, data.GetNumberOfPoints(), nx, ny))
    for i, j in ((0, 0), (nx - 1, 0), (0, ny - 1), (nx // 2, ny // 3), (nx - 1, ny - 1)):
        p = data.GetPoint(j * nx + i)
        if max(abs(p[0] - x[i]), abs(p[1] - y[j]), abs(p[2])) > 1e-9:
            fail("point (%d, %d) is at %s, the grid says (%g, %g, 0)" % (i, j, p, x[i], y[j]))
    pd = data.GetPointData()
    names = sorted(pd.GetArrayName(a) for a in range(pd.GetNumberOfArrays()))
    if names != fields:
        fail("t = %g: arrays %s, the file has %s" % (tk, names, fields))
    for name in fields:
        got = vtk_to_numpy(pd.GetArray(name))
        want = f["snapshots/" + name][k].ravel()  # ny x nx, x fastest: VTK's point order
        if got.shape != want.shape or not np.array_equal(got, want):
            fail("t = %g: %s differs from the file (max %g)" % (tk, name, np.max(np.abs(got - want))))

print("paraview: %s read by ParaView's XDMF reader: %d time steps (%s), %d x %d points, arrays %s, "
      "every value as in the HDF5 file" % (os.path.basename(xdmf_path), len(times),
                                           ", ".join("%g" % v for v in times), nx, ny, ", ".join(fields)))
for kind, chunks in paths.items():
    print("paraview: chunks with a %s block: %s" % (kind, " ".join(chunks)))
