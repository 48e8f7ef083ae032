# SCM deformable soil, 1 km x 1 km at 2 cm resolution (50 000 x 50 000
# divisions, 2.5e9 nodes of which only the touched ones are stored), soil as
# in scm_50x50.yaml; the patch of issue 6's memory figure ("a few hundred MB
# after a 1 km drive", bench/bench_scm_memory.cpp).
Name: SCM soil 1 km x 1 km
Type: Terrain
Template: SCMTerrain

Patch dimensions:
  Length: 1000    # m, along x
  Width: 1000     # m, along y
Grid spacing: 0.02   # m

Soil parameters:
  Bekker Kphi: 2.0e+6              # Pa/m^n
  Bekker Kc: 0                     # Pa/m^(n-1)
  Bekker n exponent: 1.1
  Mohr cohesive limit: 0           # Pa
  Mohr friction limit: 30          # deg
  Janosi shear coefficient: 0.01   # m
  Elastic stiffness: 2.0e+8        # Pa/m
  Damping: 3.0e+4                  # Pa s/m

Threads: 0

# the grid CSV and the PNG/SVG sinkage, height, pressure and footprint
# images, written at the end of a run (relative to the working folder); a
# 1 km footprint is shown in blocks of nodes, at most 2048 pixels a side
Output:
  Prefix: out/scm_1km
  Largest Image Side: 2048
