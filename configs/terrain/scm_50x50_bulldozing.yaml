# As scm_50x50.yaml, with bulldozing (soil pushed to the rims of the ruts,
# eroded to 40 deg).  SCM deformable soil for the HMMWV scenario: a 50 m x 50 m patch
# at 5 cm resolution (1000 x 1000 divisions) centred on the origin, keys as
# in Chrono's SCM JSON (chrono-vehicle-data/cosim/terrain/scm_*.json).
Name: SCM soil 50 m x 50 m, bulldozing
Type: Terrain
Template: SCMTerrain

Patch dimensions:
  Length: 50      # m, along x
  Width: 50       # m, along y
Grid spacing: 0.05   # m

Soil parameters:
  Bekker Kphi: 2.0e+6              # Pa/m^n
  Bekker Kc: 0                     # Pa/m^(n-1)
  Bekker n exponent: 1.1
  Mohr cohesive limit: 0           # Pa
  Mohr friction limit: 30          # deg
  Janosi shear coefficient: 0.01   # m
  Elastic stiffness: 2.0e+8        # Pa/m
  Damping: 3.0e+4                  # Pa s/m

# threads for the soil (0: all cores, or `motive run --threads N`); MOTIVE_SCM_THREADS overrides
Threads: 0

Bulldozing:
  Erosion Angle (deg): 40
  Flow Factor: 1.0
  Erosion Iterations: 3

Output:
  # relative to the working folder: out/hmmwv_scm_bulldozing_sinkage.csv (the grid), _sinkage,
  # _height, _pressure and _footprint .png and the .svg overviews with colour bars
  Prefix: out/hmmwv_scm_bulldozing
